"""``robodyn export`` end to end with typer's CliRunner."""

from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

import numpy as np
import pytest
import typer
from typer.testing import CliRunner

from oracles.arms import STANFORD as STANFORD_ORACLE
from oracles.pinocchio_dh import gravity_vector, inverse_dynamics
from robodyn.cli.export_command import register
from support.cli_apps import app_with

EXERCISES = Path(__file__).resolve().parents[2] / "exercises"
STANFORD = EXERCISES / "robots" / "stanford.yaml"
E10 = EXERCISES / "unidad05" / "u05-e10.yaml"

@pytest.fixture()
def app() -> typer.Typer:
    return app_with(register)


def test_python_export_writes_a_module_that_matches_pinocchio(app, tmp_path):
    out = tmp_path / "stanford.py"
    result = CliRunner().invoke(app, ["export", str(STANFORD), "--lang", "python", "-o", str(out)])
    assert result.exit_code == 0, result.output
    spec = importlib.util.spec_from_file_location("stanford", out)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    q = np.array([0.3, -0.7, 0.6, 1.1, -0.4, 0.8])
    qd = np.array([0.5, -0.2, 0.1, 0.9, 0.3, -0.6])
    qdd = np.array([-0.3, 0.4, 0.2, -0.1, 0.7, 0.2])
    np.testing.assert_allclose(module.tau(q, qd, qdd), inverse_dynamics(STANFORD_ORACLE, q, qd, qdd),
                               atol=1e-9)
    np.testing.assert_allclose(module.G(q), gravity_vector(STANFORD_ORACLE, q), atol=1e-9)


def test_python_export_without_output_prints_the_module(app):
    result = CliRunner().invoke(app, ["export", str(E10), "--lang", "python"])
    assert result.exit_code == 0
    assert "def tau(q, qd, qdd, *," in result.output and "def M(q, *," in result.output


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
def test_c_export_writes_source_and_header_with_the_prefix(app, tmp_path):
    out = tmp_path / "arm.c"
    result = CliRunner().invoke(app, ["export", str(STANFORD), "--lang", "c", "-o", str(out),
                                      "--prefix", "arm_"])
    assert result.exit_code == 0, result.output
    header = (tmp_path / "arm.h").read_text()
    assert "void arm_M(const double *q, double *M);" in header
    assert '#include "arm.h"' in out.read_text()


def test_c_export_to_stdout_is_one_self_contained_file(app):
    result = CliRunner().invoke(app, ["export", str(E10), "--lang", "c"])
    assert result.exit_code == 0
    assert '#include "' not in result.output
    assert "void robodyn_G(const double *q, double *G, const double params[]);" in result.output


def test_octave_export_needs_a_folder_and_writes_four_function_files(app, tmp_path):
    result = CliRunner().invoke(app, ["export", str(E10), "--lang", "octave"])
    assert result.exit_code == 2 and "-o" in result.output
    folder = tmp_path / "octave"
    result = CliRunner().invoke(app, ["export", str(E10), "--lang", "octave", "-o", str(folder)])
    assert result.exit_code == 0
    assert sorted(p.name for p in folder.iterdir()) == ["robodyn_C.m", "robodyn_G.m",
                                                        "robodyn_M.m", "robodyn_tau.m"]


def test_export_refuses_to_overwrite_the_exercise_file(app, tmp_path):
    copy = tmp_path / "e10.yaml"
    copy.write_text(E10.read_text(encoding="utf-8"), encoding="utf-8")
    before = copy.read_text(encoding="utf-8")
    result = CliRunner().invoke(app, ["export", str(copy), "--lang", "python", "-o", str(copy)])
    assert result.exit_code == 2 and "overwrite" in result.output
    assert copy.read_text(encoding="utf-8") == before


def test_export_of_a_body_exercise_is_a_clear_error(app):
    result = CliRunner().invoke(app, ["export", str(EXERCISES / "unidad05" / "u05-e09.yaml")])
    assert result.exit_code == 2
    assert "only robot exercises" in result.output


@pytest.mark.parametrize("name", ["y\nint injected = 1;\n.c", 'x".c', "9.c", "foo.h", "robot"])
def test_a_c_output_name_that_would_break_the_include_or_the_guard_is_refused(app, tmp_path, name):
    result = CliRunner().invoke(app, ["export", str(E10), "--target", "c", "-o", str(tmp_path / name)])
    assert result.exit_code == 2 and "-o" in result.output
    assert list(tmp_path.iterdir()) == []


def test_every_output_is_checked_before_the_first_is_written(app, tmp_path):
    (tmp_path / "dir.c").mkdir()      # the source's name is taken by a folder
    result = CliRunner().invoke(app, ["export", str(E10), "--target", "c", "-o", str(tmp_path / "dir.c")])
    assert result.exit_code == 2 and "a folder" in result.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dir.c"]   # no dir.h left behind


def test_export_takes_a_timeout(app, tmp_path):
    result = CliRunner().invoke(app, ["export", str(E10), "--timeout", "0.01", "-o", str(tmp_path / "m.py")])
    assert result.exit_code == 3 and "time limit of 0.01 s" in result.output
    assert list(tmp_path.iterdir()) == []
