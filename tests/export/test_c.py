"""The C backend: generated sources compile with -Wall -Werror and match Pinocchio."""

from __future__ import annotations

import ctypes
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from oracles.arms import E10, PUMA, check_against_oracle, e10_oracle, states
from robodyn.solvers.export.c import c_sources


def _compile(tmp_path: Path, model, prefix: str = "robodyn_") -> ctypes.CDLL:
    source = tmp_path / "robot.c"
    code, header = c_sources(model, "robot.h", prefix)
    source.write_text(code)
    (tmp_path / "robot.h").write_text(header)
    library = tmp_path / "librobot.so"
    subprocess.run(["gcc", "-O2", "-std=c99", "-Wall", "-Werror", "-shared", "-fPIC",
                    "-o", str(library), str(source), "-lm"], check=True, capture_output=True)
    return ctypes.CDLL(str(library))


def _c_functions(library, prefix: str, n: int, params=None):
    def array(x):
        return np.ascontiguousarray(x, dtype=float).ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    extra = () if params is None else (array(params),)

    def call(name, shape, *inputs):
        out = np.zeros(shape)
        getattr(library, prefix + name)(*(array(x) for x in inputs), array_out(out), *extra)
        return out

    def array_out(out):
        return out.ctypes.data_as(ctypes.POINTER(ctypes.c_double))

    return (lambda q, qd, qdd: call("tau", n, q, qd, qdd), lambda q: call("M", (n, n), q),
            lambda q, qd: call("C", (n, n), q, qd), lambda q: call("G", n, q))


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
def test_generated_c_for_the_puma_560_compiles_strictly_and_matches_pinocchio(tmp_path, exercise_model):
    library = _compile(tmp_path, exercise_model("robots/puma560.yaml"), prefix="puma_")
    q, qd, qdd = states(6, 4, seed=11)
    check_against_oracle(_c_functions(library, "puma_", 6), PUMA, q, qd, qdd)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
def test_generated_c_reads_free_parameters_from_params_in_header_order(tmp_path, exercise_model):
    model = exercise_model("unidad05/u05-e10.yaml")
    library = _compile(tmp_path, model)
    header = (tmp_path / "robot.h").read_text()
    order = [p.name for p in model.parameters]
    assert "Free parameters (params[] order): " + ", ".join(
        f"{i}: {name}" for i, name in enumerate(order)) in header
    assert "void robodyn_tau(const double *q, const double *qd, const double *qdd, double *tau, " \
           "const double params[]);" in header
    params = np.array([E10[name] for name in order])
    q, qd, qdd = states(3, 3, seed=5)
    check_against_oracle(_c_functions(library, "robodyn_", 3, params), e10_oracle(E10), q, qd, qdd)
