"""The robodyn command end to end: exit codes, stdout and stderr."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robodyn.cli.main import app

UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
runner = CliRunner()


def test_solve_json_gives_the_cone_in_the_contract():
    result = runner.invoke(app, ["solve", str(UNIT / "u05-e09.yaml"), "--format", "json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["id"] == "u05-e09"
    assert data["results"]["center_of_mass"] == ["0", "0", "h/4"]
    assert data["results"]["inertia"]["1"][2][2] == "3*m*R**2/10"
    assert round(data["numeric"]["mass"], 2) == 2827.43


def test_validate_accepts_the_unit05_files():
    files = sorted(str(f) for f in UNIT.glob("u05-e*.yaml"))
    result = runner.invoke(app, ["validate", *files])
    assert result.exit_code == 0, result.output
    assert result.stdout.count("ok: ") == len(files)


def test_bad_file_gives_a_located_message_and_exit_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("id: x\nkind: body\nstatement: s\nbody:\n  shape: cone\n  dimensions: {radius: R}\n  mass: m\n")
    for command in (["solve", str(bad)], ["solve", str(bad), "--format", "json"], ["validate", str(bad)]):
        result = runner.invoke(app, command)
        assert result.exit_code == 2
        assert f"{bad}:6: body.dimensions: missing key 'height'" in result.stderr
        assert "Traceback" not in result.output + result.stderr
        assert result.stdout == ""


def test_validate_reports_every_bad_file_and_goes_on(tmp_path):
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    result = runner.invoke(app, ["validate", str(empty), str(UNIT / "u05-e01.yaml"), str(tmp_path / "nope.yaml")])
    assert result.exit_code == 2
    assert "the file is empty" in result.stderr and "no such file" in result.stderr
    assert "ok: " in result.stdout


def test_help_explains_the_commands():
    result = runner.invoke(app, ["--help"])
    assert result.exit_code == 0
    for command in ("solve", "validate"):
        assert command in result.stdout
    solve_help = runner.invoke(app, ["solve", "--help"])
    assert "--format" in solve_help.stdout and "--lang" in solve_help.stdout


def test_console_script_prints_no_traceback_for_a_bad_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_bytes(b"id: x\nkind: body\nstatement: \xff\n")
    robodyn = Path(sys.executable).with_name("robodyn")
    if not robodyn.exists():
        pytest.skip("the robodyn console script is not installed in this environment")
    completed = subprocess.run([str(robodyn), "solve", str(bad)], capture_output=True, text=True)
    assert completed.returncode == 2
    assert completed.stderr.strip() == f"error: {bad}:3: byte 0xff is not UTF-8 (hint: save the file as UTF-8)"


def test_form_cse_shows_temporaries_then_results_and_json_carries_them():
    path = str(UNIT / "u05-e10.yaml")
    text = runner.invoke(app, ["solve", path, "--form", "cse"])
    assert text.exit_code == 0, text.output
    assert "t₁ = " in text.stdout and "τ₁ = " in text.stdout and "M₁₁ = " in text.stdout
    data = json.loads(runner.invoke(app, ["solve", path, "--form", "cse", "--format", "json"]).stdout)
    temporaries = data["results"]["cse"]["tau"]["temporaries"]
    assert temporaries[0][0] == "t1" and "tau" not in data["results"]     # compact (no --expand)
    readable = json.loads(runner.invoke(app, ["solve", path, "--format", "json"]).stdout)
    assert "cse" not in readable["results"]


def test_unknown_form_is_a_usage_error():
    result = runner.invoke(app, ["solve", str(UNIT / "u05-e10.yaml"), "--form", "short"])
    assert result.exit_code == 2
