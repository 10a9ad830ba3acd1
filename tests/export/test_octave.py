"""The Octave backend: one function file per quantity, by their text (and run when Octave is here)."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest

from oracles.arms import PUMA, TOLERANCE
from oracles.pinocchio_dh import gravity_vector
from robodyn.solvers.export.octave import octave_files


def test_octave_files_have_one_function_per_quantity(exercise_model):
    files = octave_files(exercise_model("unidad05/u05-e10.yaml"), prefix="prr_")
    assert sorted(files) == ["prr_C.m", "prr_G.m", "prr_M.m", "prr_tau.m"]
    assert files["prr_tau.m"].startswith("function tau = prr_tau(q, qd, qdd, params)\n")
    assert files["prr_M.m"].startswith("function M = prr_M(q, params)\n")
    assert files["prr_C.m"].startswith("function C = prr_C(q, qd, params)\n")
    assert files["prr_G.m"].startswith("function G = prr_G(q, params)\n")
    assert all(text.rstrip().endswith("end") for text in files.values())


def test_octave_headers_number_parameters_as_octave_indexes_them(exercise_model):
    # params(1) is the first parameter in Octave: the header must say "1: ...", not "0: ..."
    files = octave_files(exercise_model("unidad05/u05-e10.yaml"), prefix="prr_")
    header = next(line for line in files["prr_tau.m"].splitlines() if "Free parameters" in line)
    assert "(params[] order): 1: Ix3, 2: Iy3" in header
    assert "params(1)" in files["prr_tau.m"] and "params(0)" not in files["prr_tau.m"]


@pytest.mark.skipif(shutil.which("octave") is None, reason="octave is not installed")
def test_octave_files_run_and_match_pinocchio(tmp_path, exercise_model):
    files = octave_files(exercise_model("robots/puma560.yaml"))
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    q = np.array([0.1, -0.4, 0.3, 0.9, -0.2, 0.5])
    script = f"disp(num2str(robodyn_G([{' '.join(map(str, q))}]).', 17))"
    result = subprocess.run(["octave", "--no-gui", "--quiet", "--eval", script], cwd=tmp_path,
                            check=True, capture_output=True, text=True)
    G = np.array([float(v) for v in result.stdout.split()])
    np.testing.assert_allclose(G, gravity_vector(PUMA, q), atol=TOLERANCE)
