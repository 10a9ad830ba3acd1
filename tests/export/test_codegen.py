"""Generated Python and C code against Pinocchio; Octave files by their text.

The Puma 560 oracle is typed here from the Robotics Toolbox's table (not read from our
exercise file), so the test checks the file, the fast path and the printers together.
"""

from __future__ import annotations

import ctypes
import importlib.util
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from oracles.pinocchio_dh import (DHLink, DHRobot, coriolis_matrix, gravity_vector,
                                  inverse_dynamics, mass_matrix)
from robodyn.solvers.export import codegen
from robodyn.solvers.robots.cse.model import fast_model
from robodyn.solvers.exercise.loader import load_exercise

EXERCISES = Path(__file__).resolve().parents[2] / "exercises"
TOLERANCE = 1e-9
HALF_PI = math.pi / 2

# rtb.models.DH.Puma560(): (alpha, a, d), mass, r, diag(I); standard DH, rigid body only.
PUMA = DHRobot("standard", (
    DHLink("revolute", HALF_PI, 0, 0, 0, 0.0, (0, 0, 0), np.diag([0, 0.35, 0])),
    DHLink("revolute", 0, 0.4318, 0, 0, 17.4, (-0.3638, 0.006, 0.2275), np.diag([0.13, 0.524, 0.539])),
    DHLink("revolute", -HALF_PI, 0.0203, 0.15005, 0, 4.8, (-0.0203, -0.0141, 0.070),
           np.diag([0.066, 0.086, 0.0125])),
    DHLink("revolute", HALF_PI, 0, 0.4318, 0, 0.82, (0, 0.019, 0), np.diag([1.8e-3, 1.3e-3, 1.8e-3])),
    DHLink("revolute", -HALF_PI, 0, 0, 0, 0.34, (0, 0, 0), np.diag([0.3e-3, 0.4e-3, 0.3e-3])),
    DHLink("revolute", 0, 0, 0, 0, 0.09, (0, 0, 0.032), np.diag([0.15e-3, 0.15e-3, 0.04e-3])),
), gravity=(0, 0, -9.81))

# Seed exercise 10 (PRR, modified DH, gravity along -x0) with these positive parameters.
E10 = {"L1": 0.4, "L2": 0.3, "L3": 0.5, "Le": 0.1, "l1": 0.2, "l2": 0.15, "l3": 0.25,
       "m1": 3.0, "m2": 2.0, "m3": 1.5, "Ix1": 0.02, "Iy1": 0.03, "Iz1": 0.04, "Ix2": 0.05,
       "Iy2": 0.06, "Iz2": 0.07, "Ix3": 0.08, "Iy3": 0.09, "Iz3": 0.011, "g": 9.81}


def e10_oracle(p: dict) -> DHRobot:
    return DHRobot("modified", (
        DHLink("prismatic", 0, p["L1"], 0, 0, p["m1"], (0, 0, -p["l1"]), np.diag([p["Ix1"], p["Iy1"], p["Iz1"]])),
        DHLink("revolute", -HALF_PI, 0, p["L2"], 0, p["m2"], (0, 0, -p["l2"]), np.diag([p["Ix2"], p["Iy2"], p["Iz2"]])),
        DHLink("revolute", HALF_PI, 0, p["L3"], 0, p["m3"], (0, 0, p["l3"]), np.diag([p["Ix3"], p["Iy3"], p["Iz3"]])),
    ), gravity=(-p["g"], 0, 0))


def exercise_model(relative: str):
    exercise = load_exercise(EXERCISES / relative)
    return fast_model(exercise.problem.robot, exercise.problem.values)


def import_module(path: Path):
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def states(n: int, count: int, seed: int = 3):
    rng = np.random.default_rng(seed)
    return rng.uniform(-2, 2, size=(3, count, n))


def check_against_oracle(functions, oracle: DHRobot, q, qd, qdd):
    """``functions`` = (tau, M, C, G) callables on one state; compare with Pinocchio."""
    tau, M, C, G = functions
    for k in range(len(q)):
        np.testing.assert_allclose(tau(q[k], qd[k], qdd[k]),
                                   inverse_dynamics(oracle, q[k], qd[k], qdd[k]), atol=TOLERANCE)
        np.testing.assert_allclose(M(q[k]), mass_matrix(oracle, q[k]), atol=TOLERANCE)
        np.testing.assert_allclose(C(q[k], qd[k]), coriolis_matrix(oracle, q[k], qd[k]), atol=TOLERANCE)
        np.testing.assert_allclose(G(q[k]), gravity_vector(oracle, q[k]), atol=TOLERANCE)


def test_generated_python_for_the_puma_560_matches_pinocchio_single_and_batched(tmp_path):
    path = tmp_path / "puma.py"
    path.write_text(codegen.python_module(exercise_model("robots/puma560.yaml")))
    puma = import_module(path)
    q, qd, qdd = states(6, 4)
    check_against_oracle((puma.tau, puma.M, puma.C, puma.G), PUMA, q, qd, qdd)
    # A batch gives the per-state answers stacked, shapes (B, N) and (B, N, N).
    tau, M, C, G = puma.tau(q, qd, qdd), puma.M(q), puma.C(q, qd), puma.G(q)
    assert tau.shape == (4, 6) and M.shape == (4, 6, 6) and C.shape == (4, 6, 6) and G.shape == (4, 6)
    for k in range(4):
        np.testing.assert_allclose(tau[k], inverse_dynamics(PUMA, q[k], qd[k], qdd[k]), atol=TOLERANCE)
        np.testing.assert_allclose(M[k], mass_matrix(PUMA, q[k]), atol=TOLERANCE)
        np.testing.assert_allclose(C[k], coriolis_matrix(PUMA, q[k], qd[k]), atol=TOLERANCE)
        np.testing.assert_allclose(G[k], gravity_vector(PUMA, q[k]), atol=TOLERANCE)


def test_generated_python_takes_free_parameters_as_keyword_arguments(tmp_path):
    model = exercise_model("unidad05/u05-e10.yaml")   # no values: every parameter is free
    path = tmp_path / "prr.py"
    path.write_text(codegen.python_module(model))
    prr = import_module(path)
    assert set(prr.PARAMETERS) == {p.name for p in model.parameters}
    params = {name: E10[name] for name in prr.PARAMETERS}
    q, qd, qdd = states(3, 3)
    functions = (lambda *a: prr.tau(*a, **params), lambda *a: prr.M(*a, **params),
                 lambda *a: prr.C(*a, **params), lambda *a: prr.G(*a, **params))
    check_against_oracle(functions, e10_oracle(E10), q, qd, qdd)
    with pytest.raises(TypeError):
        prr.tau(q[0], qd[0], qdd[0])   # parameters are required
    with pytest.raises(ValueError):
        prr.M(np.zeros(4), **params)   # wrong number of joints


def _compile(tmp_path: Path, model, prefix: str = "robodyn_") -> ctypes.CDLL:
    source = tmp_path / "robot.c"
    code, header = codegen.c_sources(model, "robot.h", prefix)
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
def test_generated_c_for_the_puma_560_compiles_strictly_and_matches_pinocchio(tmp_path):
    library = _compile(tmp_path, exercise_model("robots/puma560.yaml"), prefix="puma_")
    q, qd, qdd = states(6, 4, seed=11)
    check_against_oracle(_c_functions(library, "puma_", 6), PUMA, q, qd, qdd)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
def test_generated_c_reads_free_parameters_from_params_in_header_order(tmp_path):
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


def test_octave_files_have_one_function_per_quantity():
    files = codegen.octave_files(exercise_model("unidad05/u05-e10.yaml"), prefix="prr_")
    assert sorted(files) == ["prr_C.m", "prr_G.m", "prr_M.m", "prr_tau.m"]
    assert files["prr_tau.m"].startswith("function tau = prr_tau(q, qd, qdd, params)\n")
    assert files["prr_M.m"].startswith("function M = prr_M(q, params)\n")
    assert files["prr_C.m"].startswith("function C = prr_C(q, qd, params)\n")
    assert files["prr_G.m"].startswith("function G = prr_G(q, params)\n")
    assert all(text.rstrip().endswith("end") for text in files.values())


@pytest.mark.skipif(shutil.which("octave") is None, reason="octave is not installed")
def test_octave_files_run_and_match_pinocchio(tmp_path):
    files = codegen.octave_files(exercise_model("robots/puma560.yaml"))
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    q = np.array([0.1, -0.4, 0.3, 0.9, -0.2, 0.5])
    script = f"disp(num2str(robodyn_G([{' '.join(map(str, q))}]).', 17))"
    result = subprocess.run(["octave", "--no-gui", "--quiet", "--eval", script], cwd=tmp_path,
                            check=True, capture_output=True, text=True)
    G = np.array([float(v) for v in result.stdout.split()])
    np.testing.assert_allclose(G, gravity_vector(PUMA, q), atol=TOLERANCE)


def test_generated_python_batch_across_chunks_matches_single_states_and_pinocchio(tmp_path):
    # More states than one kernel chunk, angles near ±pi where tan(q/2) is large (cos and
    # sin come from the half-angle tangent): every state must still be Pinocchio's.
    path = tmp_path / "puma.py"
    path.write_text(codegen.python_module(exercise_model("robots/puma560.yaml")))
    puma = import_module(path)
    count = puma.CHUNK + 3
    q, qd, qdd = states(6, count, seed=17)
    q[-1] = [math.pi, -math.pi, math.pi - 1e-9, -math.pi + 1e-12, 3 * math.pi, 0.0]
    q[puma.CHUNK] = [1e-15, -1e-15, math.pi / 2, -math.pi / 2, 2 * math.pi, -3.0]
    tau, M = puma.tau(q, qd, qdd), puma.M(q)
    assert tau.shape == (count, 6) and M.shape == (count, 6, 6)
    for k in (0, puma.CHUNK - 1, puma.CHUNK, count - 1):
        np.testing.assert_allclose(tau[k], inverse_dynamics(PUMA, q[k], qd[k], qdd[k]), atol=TOLERANCE)
        np.testing.assert_allclose(tau[k], puma.tau(q[k], qd[k], qdd[k]), atol=1e-12)
        np.testing.assert_allclose(M[k], mass_matrix(PUMA, q[k]), atol=TOLERANCE)
    # One configuration broadcast against a batch of velocities.
    G = puma.G(q[0])
    C = puma.C(q[0], qd[:3])
    assert C.shape == (3, 6, 6)
    np.testing.assert_allclose(C[2], coriolis_matrix(PUMA, q[0], qd[2]), atol=TOLERANCE)
    np.testing.assert_allclose(G, gravity_vector(PUMA, q[0]), atol=TOLERANCE)
