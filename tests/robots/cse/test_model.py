"""The fast Newton-Euler path against Pinocchio and against the seed's closed form.

Random numeric robots (both DH conventions, prismatic joints, a tool with a wrench) are
evaluated straight from the CSE programs and compared with Pinocchio's RNEA, CRBA,
computeCoriolisMatrix (the Christoffel C) and generalized gravity.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from oracles.pinocchio_dh import (DHRobot, coriolis_matrix, gravity_vector, inverse_dynamics,
                                  mass_matrix)
from oracles.random_robots import dh_robots
from robodyn.solvers.robots.cse.model import fast_model
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.exercise.model import Link, Robot, Tool

EXERCISES = Path(__file__).resolve().parents[3] / "exercises"
TOLERANCE = 1e-9


def exact(x: float) -> sp.Expr:
    """A float as an exact number; multiples of pi/2 (the usual DH twists) exactly."""
    quarter = x / (math.pi / 2)
    if abs(quarter - round(quarter)) < 1e-12:
        return sp.pi * sp.Integer(round(quarter)) / 2
    return sp.Rational(repr(float(x)))


def robot_from_dh(dh: DHRobot, tool=None, wrench=None) -> Robot:
    """The robodyn model of an oracle robot (same table, exact numbers)."""
    links = []
    for i, l in enumerate(dh.links, start=1):
        q = sp.Symbol(f"q{i}", real=True)
        if l.joint == "revolute":
            theta, d, offset = q + exact(l.theta), exact(l.d), exact(l.theta)
        else:
            theta, d, offset = exact(l.theta), q + exact(l.d), exact(l.d)
        links.append(Link(l.joint, q, exact(l.alpha), exact(l.a), d, theta, offset,
                          exact(l.mass), sp.ImmutableMatrix([exact(c) for c in l.com]),
                          sp.ImmutableMatrix(3, 3, [exact(v) for row in l.inertia for v in row])))
    extra = {}
    if tool is not None:
        extra["tool"] = Tool(*(exact(v) for v in tool))
    if wrench is not None:
        extra["tool_force"] = sp.ImmutableMatrix([exact(v) for v in wrench[0]])
        extra["tool_moment"] = sp.ImmutableMatrix([exact(v) for v in wrench[1]])
    return Robot(dh.convention, tuple(links), sp.ImmutableMatrix([exact(g) for g in dh.gravity]),
                 **extra)


def evaluate(block, env: dict) -> np.ndarray:
    """Run a CSE block with numbers (slow, but shares nothing with the code generator)."""
    env = dict(env)
    for temp, expr in block.assignments:
        env[temp] = sp.Float(expr.xreplace(env).evalf(30), 30)
    return np.array(block.outputs.xreplace(env).evalf(), dtype=float)


def state_env(model, q, qd, qdd) -> dict:
    values = {}
    for symbols, numbers in ((model.q, q), (model.qd, qd), (model.qdd, qdd)):
        values.update({s: sp.Float(float(v), 30) for s, v in zip(symbols, numbers)})
    return values


tools = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 4)
wrenches = st.tuples(st.tuples(*[st.floats(-5, 5, allow_nan=False)] * 3),
                     st.tuples(*[st.floats(-5, 5, allow_nan=False)] * 3))


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(dh=dh_robots(max_joints=6), tool=tools, wrench=wrenches, seed=st.integers(0, 2**32 - 1))
def test_random_robots_match_pinocchio_tau_M_C_G(dh, tool, wrench, seed):
    # Every intermediate is a temporary, so the straight-line program is the whole model.
    model = fast_model(robot_from_dh(dh, tool, wrench))
    rng = np.random.default_rng(seed)
    q, qd, qdd = rng.uniform(-2, 2, size=(3, dh.n_joints))
    env = state_env(model, q, qd, qdd)
    tau, M = evaluate(model.tau, env).ravel(), evaluate(model.M, env)
    C, G = evaluate(model.C, env), evaluate(model.G, env).ravel()
    np.testing.assert_allclose(tau, inverse_dynamics(dh, q, qd, qdd, tool, wrench), atol=TOLERANCE)
    np.testing.assert_allclose(M, mass_matrix(dh, q), atol=TOLERANCE)
    np.testing.assert_allclose(C, coriolis_matrix(dh, q, qd), atol=TOLERANCE)
    # G is gravity alone; the tool wrench's torques J_e^T w are their own block.
    np.testing.assert_allclose(G, inverse_dynamics(dh, q, 0 * q, 0 * q), atol=TOLERANCE)
    W = np.zeros(dh.n_joints) if model.tool_wrench_torque is None else \
        evaluate(model.tool_wrench_torque, env).ravel()
    with_wrench = inverse_dynamics(dh, q, 0 * q, 0 * q, tool, wrench)
    np.testing.assert_allclose(W, with_wrench - inverse_dynamics(dh, q, 0 * q, 0 * q), atol=TOLERANCE)
    np.testing.assert_allclose(M @ qdd + C @ qd + G + W, tau, atol=TOLERANCE)


def test_christoffel_C_makes_Mdot_minus_2C_skew_for_the_stanford_arm():
    # Stanford arm: a prismatic joint among revolute ones. Mdot by a central difference.
    exercise = load_exercise(EXERCISES / "robots" / "stanford.yaml")
    model = fast_model(exercise.problem.robot, exercise.problem.values)
    rng = np.random.default_rng(7)
    q, qd = rng.uniform(-1, 1, size=(2, 6))
    q[2] = 0.5
    h = 1e-6
    zeros = np.zeros(6)
    M_plus = evaluate(model.M, state_env(model, q + h * qd, zeros, zeros))
    M_minus = evaluate(model.M, state_env(model, q - h * qd, zeros, zeros))
    Mdot = (M_plus - M_minus) / (2 * h)
    C = evaluate(model.C, state_env(model, q, qd, zeros))
    S = Mdot - 2 * C
    np.testing.assert_allclose(S, -S.T, atol=1e-6)


def test_seed_exercise_10_tau_1_is_the_corrected_closed_form():
    # PRR robot of the seed (Fig. 4): the slider's own mass m1 moves with d1 as well, so
    # tau_1 = (m1 + m2 + m3) d1_ddot - m3 (L3 + l3) (s2 theta2_ddot + c2 theta2_dot^2).
    exercise = load_exercise(EXERCISES / "unidad05" / "u05-e10.yaml")
    robot = exercise.problem.robot
    model = fast_model(robot)
    s = exercise.symbols
    d1dd, t2, t2d, t2dd = (robot.qdd[0], robot.q[1], robot.qd[1], robot.qdd[1])
    expected = ((s["m1"] + s["m2"] + s["m3"]) * d1dd
                - s["m3"] * (s["L3"] + s["l3"]) * (sp.sin(t2) * t2dd + sp.cos(t2) * t2d ** 2))
    assert sp.simplify(sp.expand(model.tau.expanded()[0] - expected)) == 0
    # Free symbols left by an exercise without values are the model's parameters.
    assert {p.name for p in model.parameters} >= {"m1", "m2", "m3", "L3", "l3", "g"}


def test_values_are_baked_in_and_leave_no_parameters():
    exercise = load_exercise(EXERCISES / "robots" / "puma560.yaml")
    model = fast_model(exercise.problem.robot, exercise.problem.values)
    assert model.parameters == ()
    assert model.n == 6 and model.M.outputs.shape == (6, 6) and model.tau.outputs.shape == (6, 1)


@pytest.mark.parametrize("name", ["puma560", "panda", "stanford"])
def test_real_arm_exercise_files_load(name):
    exercise = load_exercise(EXERCISES / "robots" / f"{name}.yaml")
    robot = exercise.problem.robot
    assert exercise.kind == "robot"
    assert len(robot.links) == {"puma560": 6, "panda": 7, "stanford": 6}[name]
    # Every named parameter has a value, so exporting bakes everything in.
    names = set()
    for link in robot.links:
        for part in (link.a, link.d, link.mass, link.com, link.inertia):
            names |= {sym.name for sym in part.free_symbols} - {link.q.name}
    assert names <= {sym.name for sym in exercise.problem.values}


def test_puma_560_tau_fits_in_360_operations_after_cse():
    # SYMORO's customized Newton-Euler gives the Puma's tau in about 340 operations; the
    # count is sympy count_ops over assignments + outputs, deterministic (not a timing).
    exercise = load_exercise(EXERCISES / "robots" / "puma560.yaml")
    model = fast_model(exercise.problem.robot, exercise.problem.values)
    assert model.tau.operations() <= 360


def test_parallel_axes_and_a_slider_between_them_match_pinocchio():
    # Joints 1-2-3 revolute with zero twist (grouped as c12, c123), then a slider along a
    # parallel axis and one more revolute joint: the regrouped inertias of every link and
    # the grouped rotations must still give Pinocchio's tau, M, C and G.
    from oracles.pinocchio_dh import DHLink
    inertia = np.array([[0.3, 0.01, -0.02], [0.01, 0.2, 0.03], [-0.02, 0.03, 0.1]])
    dh = DHRobot("modified", (
        DHLink("revolute", 0.0, 0.0, 0.1, 0.2, 2.0, (0.1, 0.05, 0.02), inertia),
        DHLink("revolute", 0.0, 0.5, 0.0, -0.4, 1.5, (0.2, -0.03, 0.01), 0.5 * inertia),
        DHLink("revolute", 0.0, 0.4, 0.05, 0.0, 1.0, (0.15, 0.02, -0.04), 0.3 * inertia),
        DHLink("prismatic", 0.0, 0.3, 0.1, 0.3, 0.8, (0.01, 0.02, 0.1), 0.2 * inertia),
        DHLink("revolute", math.pi / 2, 0.05, 0.0, 0.0, 0.5, (0.0, 0.01, 0.03), 0.1 * inertia),
    ), gravity=(0.0, -9.81, 0.0))
    model = fast_model(robot_from_dh(dh))
    rng = np.random.default_rng(11)
    q, qd, qdd = rng.uniform(-2, 2, size=(3, 5))
    env = state_env(model, q, qd, qdd)
    np.testing.assert_allclose(evaluate(model.tau, env).ravel(), inverse_dynamics(dh, q, qd, qdd),
                               atol=TOLERANCE)
    np.testing.assert_allclose(evaluate(model.M, env), mass_matrix(dh, q), atol=TOLERANCE)
    np.testing.assert_allclose(evaluate(model.C, env), coriolis_matrix(dh, q, qd), atol=TOLERANCE)
    np.testing.assert_allclose(evaluate(model.G, env).ravel(), gravity_vector(dh, q), atol=TOLERANCE)
