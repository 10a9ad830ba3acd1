"""`robodyn solve FILE --items`: the paths a student may answer, whole results then entries."""

from pathlib import Path

from typer.testing import CliRunner

from robodyn.cli.main import app

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


def test_items_of_the_cone_are_whole_paths_then_entries():
    result = CliRunner().invoke(app, ["solve", str(EXERCISES / "u05-e09.yaml"), "--items"])
    assert result.exit_code == 0, result.output
    lines = result.output.split()
    assert lines[:4] == ["mass", "center_of_mass", "inertia_com", "inertia.1"]
    assert "numeric.inertia.1" in lines and "inertia.1.3.3" in lines
    assert lines.index("numeric.mass") < lines.index("center_of_mass.1")
    assert "numeric.inertia.1.2.2" in lines


def test_items_of_the_prr_arm_name_every_entry():
    result = CliRunner().invoke(app, ["solve", str(EXERCISES / "u05-e10.yaml"), "--items"])
    assert result.exit_code == 0, result.output
    lines = result.output.split()
    assert lines[:4] == ["tau", "M", "C", "G"]
    assert {"tau.3", "M.1.2", "C.3.3", "G.2", "T.e.4.4"} <= set(lines)
    assert "skew_symmetric" not in lines and "methods_agree" not in lines
