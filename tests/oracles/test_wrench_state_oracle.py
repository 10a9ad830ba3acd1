"""Tool wrench, state numbers and drive train against Pinocchio (and a hand derivation).

The exercise files of tests/data/robots are loaded and solved as a user would (both forms);
Pinocchio gets the same arm as plain floats and computes, at the file's state and at random
states, ``pin.rnea(model, data, q, v, a, fext)`` with the environment's reaction to the tool
wrench as the external force on the last joint, CRBA, the generalized gravity and, for the
motors, ``model.armature = n² I_m``. Friction is checked against τ_f = b q̇ + f_c sgn(q̇)
written out by hand.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from oracles.from_exercise import armature_of, oracle_of, state_of
from oracles.pinocchio_dh import DHRobot, armature_model, gravity_vector, mass_matrix, rnea_with_tool_wrench
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.robots.solver import solve_robot
from robodyn.solvers.robots.symbols import by_name, substitute

DATA = Path(__file__).resolve().parents[1] / "data" / "robots"
TOL = 1e-9


def _vec(x) -> np.ndarray:
    return np.array([float(v) for v in x], dtype=float)


def _mat(x) -> np.ndarray:
    return np.array(x.tolist(), dtype=float)


@pytest.mark.parametrize("name", ["rrr-standard-tool", "rpr-modified-tool"])
@pytest.mark.parametrize("form", ["readable", "cse"])
def test_numbers_at_the_state_match_rnea_with_external_force(name, form):
    exercise = load_exercise(DATA / f"{name}.yaml")
    numeric = solve_robot(exercise, form).numeric
    dh, tool, f, n = oracle_of(exercise)
    q, qd, qdd = state_of(exercise)
    zero = 0 * q
    np.testing.assert_allclose(_vec(numeric["tau"]), rnea_with_tool_wrench(dh, q, qd, qdd, tool, f, n),
                               atol=TOL, rtol=0)
    np.testing.assert_allclose(_mat(numeric["M"]), mass_matrix(dh, q), atol=TOL, rtol=0)
    # G is gravity alone: Pinocchio's generalized gravity, no wrench in it.
    np.testing.assert_allclose(_vec(numeric["G"]), gravity_vector(dh, q), atol=TOL, rtol=0)
    # The wrench term: what fext adds to rnea at rest with no gravity.
    no_gravity = DHRobot(dh.convention, dh.links, (0.0, 0.0, 0.0))
    np.testing.assert_allclose(_vec(numeric["tool_wrench_torque"]),
                               rnea_with_tool_wrench(no_gravity, q, zero, zero, tool, f, n),
                               atol=TOL, rtol=0)
    C = _mat(numeric["C"])
    np.testing.assert_allclose(_mat(numeric["M"]) @ qdd + C @ qd + _vec(numeric["G"])
                               + _vec(numeric["tool_wrench_torque"]), _vec(numeric["tau"]),
                               atol=TOL, rtol=0)
    assert all(isinstance(v, sp.Float) for v in numeric["tau"])


@pytest.mark.parametrize("name", ["rrr-standard-tool", "rpr-modified-tool"])
def test_symbolic_tau_with_a_tool_wrench_matches_rnea_at_random_states(name):
    exercise = load_exercise(DATA / f"{name}.yaml")
    results = solve_robot(exercise, "readable").results
    robot, named = exercise.problem.robot, by_name(exercise.problem.values)
    dh, tool, f, n = oracle_of(exercise)
    args = list(robot.q) + list(robot.qd) + list(robot.qdd)
    tau = sp.lambdify(args, substitute(results["tau"], named), "numpy")
    G = sp.lambdify(args, substitute(results["G"], named), "numpy")
    rng = np.random.default_rng(11)
    for _ in range(4):
        q, qd, qdd = rng.uniform(-2, 2, (3, len(robot.q)))
        x = [*q, *qd, *qdd]
        np.testing.assert_allclose(np.ravel(tau(*x)), rnea_with_tool_wrench(dh, q, qd, qdd, tool, f, n),
                                   atol=TOL, rtol=0)
        np.testing.assert_allclose(np.ravel(G(*x)).astype(float), gravity_vector(dh, q), atol=TOL, rtol=0)


def test_standard_rrr_gravity_on_the_vertical_joint_is_zero():
    results = solve_robot(load_exercise(DATA / "rrr-standard-tool.yaml"), "readable").results
    assert results["G"][0] == 0
    assert results["tool_wrench_torque"][0] != 0


@pytest.mark.parametrize("form", ["readable", "cse"])
def test_motors_match_pinocchio_armature_and_friction_the_hand_derivation(form):
    exercise = load_exercise(DATA / "rr-drive.yaml")
    solution = solve_robot(exercise, form)
    numeric = solution.numeric
    dh, tool, f, n = oracle_of(exercise)
    q, qd, qdd = state_of(exercise)
    armature = armature_of(exercise)
    np.testing.assert_allclose(np.diag(_mat(numeric["M_motor"])), armature, atol=TOL, rtol=0)
    model = armature_model(dh, armature)
    import pinocchio as pin
    crba = np.triu(np.array(pin.crba(model, model.createData(), q)))
    np.testing.assert_allclose(_mat(numeric["M"]) + _mat(numeric["M_motor"]),
                               crba + np.triu(crba, 1).T, atol=TOL, rtol=0)
    # Hand derivation: tau_f1 = b1 q1_dot + fc1 sgn(q1_dot), tau_f2 = b2 q2_dot.
    friction = np.array([0.8 * qd[0] + 0.3 * np.sign(qd[0]), 0.5 * qd[1]])
    np.testing.assert_allclose(_vec(numeric["friction"]), friction, atol=TOL, rtol=0)
    rigid = pin.rnea(model, model.createData(), q, qd, qdd)
    np.testing.assert_allclose(_vec(numeric["tau"]), rigid + friction, atol=TOL, rtol=0)
    if form == "readable":
        b1, fc1 = exercise.symbols["b1"], exercise.symbols["fc1"]
        qd1 = exercise.problem.robot.qd[0]
        assert solution.results["friction"][0] == b1 * qd1 + fc1 * sp.sign(qd1)
