"""Our symbolic tau, M, G and C q̇ against Pinocchio's numeric algorithms at random states.

The seed robots and the hand-built ones are solved symbolically and then evaluated with
random positive parameters; the hypothesis robots have numeric geometry from the start
(floats), as a user's robot with measured data would.
"""

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings

from oracles.pinocchio_dh import DHLink, DHRobot, coriolis_times_qd, gravity_vector, inverse_dynamics, mass_matrix
from oracles.random_robots import dh_robots, random_states
from robodyn.solvers.exercise.model import Link, Robot
from robodyn.solvers.robots.solver import solve_robot
from robodyn.solvers.expressions.numbers import as_sympy
from support.textbook_robots import planar_2r, scara_rrp_standard
from support.unit05_robots import e10_robot, e11_robot, exercise

TOL = 1e-9
WANT = ("dynamics", "matrices")


def _solve(robot: Robot, method="newton-euler", form="readable"):
    return solve_robot(exercise(robot, method, want=WANT), form).results


def _parameters(robot: Robot) -> list[sp.Symbol]:
    motion = set(robot.q) | set(robot.qd) | set(robot.qdd)
    found = set(robot.gravity.free_symbols)
    for link in robot.links:
        for part in (link.alpha, link.a, link.d, link.theta, link.mass, link.com, link.inertia):
            found |= part.free_symbols
    return sorted(found - motion, key=lambda s: s.name)


def _numeric_model(robot: Robot, values: dict) -> DHRobot:
    """The same robot as plain floats for Pinocchio (constant part of theta / d as offset)."""
    def num(x):
        return float(as_sympy(x).xreplace(values))
    links = []
    for link in robot.links:
        theta = link.theta - link.q if link.joint == "revolute" else link.theta
        d = link.d - link.q if link.joint == "prismatic" else link.d
        links.append(DHLink(link.joint, num(link.alpha), num(link.a), num(d), num(theta), num(link.mass),
                            tuple(num(v) for v in link.com),
                            tuple(tuple(num(link.inertia[i, j]) for j in range(3)) for i in range(3))))
    return DHRobot(robot.convention, tuple(links), tuple(num(v) for v in robot.gravity))


def _compare(robot: Robot, results: dict, values: dict, states: int = 5, seed: int = 0,
             oracle: DHRobot | None = None):
    oracle = oracle or _numeric_model(robot, values)
    q, qd, qdd = list(robot.q), list(robot.qd), list(robot.qdd)
    params = list(values)
    args = q + qd + qdd + params
    tau = sp.lambdify(args, results["tau"], "numpy")
    M = sp.lambdify(args, results["M"], "numpy")
    G = sp.lambdify(args, results["G"], "numpy")
    Cqd = sp.lambdify(args, results["C"] * sp.Matrix(qd), "numpy")
    p = [float(values[s]) for s in params]
    rng = np.random.default_rng(seed)
    for _ in range(states):
        qv, qdv, qddv = random_states(len(q), rng)
        x = [*qv, *qdv, *qddv, *p]
        np.testing.assert_allclose(np.ravel(tau(*x)), inverse_dynamics(oracle, qv, qdv, qddv), atol=TOL, rtol=0)
        np.testing.assert_allclose(np.asarray(M(*x), dtype=float), mass_matrix(oracle, qv), atol=TOL, rtol=0)
        np.testing.assert_allclose(np.ravel(G(*x)), gravity_vector(oracle, qv), atol=TOL, rtol=0)
        np.testing.assert_allclose(np.ravel(Cqd(*x)), coriolis_times_qd(oracle, qv, qdv), atol=TOL, rtol=0)


def _random_values(robot: Robot, seed: int) -> dict:
    rng = np.random.default_rng(seed)
    return {s: sp.Float(rng.uniform(0.2, 1.5)) for s in _parameters(robot)}


@pytest.mark.parametrize("name, build, method", [
    ("seed e10 (PRR, modified)", e10_robot, "newton-euler"),
    ("seed e11 (RRRR, modified)", e11_robot, "euler-lagrange"),
    ("planar elbow, modified", lambda: planar_2r("modified"), "newton-euler"),
    ("planar elbow, standard", lambda: planar_2r("standard"), "euler-lagrange"),
    ("SCARA-like RRP, standard", scara_rrp_standard, "newton-euler"),
])
def test_symbolic_dynamics_match_pinocchio(name, build, method):
    robot = build()
    _compare(robot, _solve(robot, method), _random_values(robot, seed=len(name)))


def _exact_angle(x: float) -> sp.Expr:
    """A special twist (0, ±pi/2, pi) exactly, as the source's tables write it; else the float."""
    for k in (-2, -1, 0, 1, 2):
        if abs(x - k * np.pi / 2) < 1e-12:
            return k * sp.pi / 2
    return sp.Float(x)


def _model_from_oracle(dh: DHRobot) -> Robot:
    """Our model of a numeric DH robot: joint i is q_i, special angles exact, the rest floats."""
    links = []
    for i, l in enumerate(dh.links, start=1):
        q = sp.Symbol(f"q{i}", real=True)
        theta = q + _exact_angle(l.theta) if l.joint == "revolute" else _exact_angle(l.theta)
        d = q + l.d if l.joint == "prismatic" else sp.Float(l.d)
        offset = _exact_angle(l.theta) if l.joint == "revolute" else sp.Float(l.d)
        links.append(Link(l.joint, q, _exact_angle(l.alpha), sp.Float(l.a), d, theta, offset, sp.Float(l.mass),
                          sp.ImmutableMatrix([sp.Float(v) for v in l.com]),
                          sp.ImmutableMatrix(3, 3, [sp.Float(v) for row in l.inertia for v in row])))
    return Robot(dh.convention, tuple(links), sp.ImmutableMatrix([sp.Float(v) for v in dh.gravity]))


# Generic float geometry makes every symbolic term survive (no cancellation): sympy needs
# minutes for four such joints, so the random robots stop at three. Six joints are covered
# by the Puma 560 below (exact data, as tables give it).
@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(dh_robots(min_joints=1, max_joints=3))
def test_random_numeric_robots_match_pinocchio(dh):
    robot = _model_from_oracle(dh)
    _compare(robot, _solve(robot), {}, states=3, oracle=dh)


def test_puma_560_matches_pinocchio():
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
    from bench_robots import puma560
    robot = puma560()
    _compare(robot, _solve(robot), {}, states=3)


def _six_joint_robot(seed: int, convention: str, n: int = 6) -> DHRobot:
    """A random serial arm as real tables have them: twists 0, ±90° or 180°, a few link
    lengths, mixed joint types, random masses, centres of mass and full inertia tensors."""
    rng = np.random.default_rng(seed)

    def tensor():
        A = rng.uniform(-0.3, 0.3, (3, 3))
        return tuple(map(tuple, (A @ A.T + 0.05 * np.eye(3)).round(3)))

    links = tuple(
        DHLink(str(rng.choice(["revolute", "revolute", "prismatic"])),
               float(rng.choice([0, np.pi / 2, -np.pi / 2, np.pi])), float(rng.choice([0, 0.3, 0.45])),
               float(rng.choice([0, 0.2, 0.1])), 0.0, float(rng.uniform(0.5, 3)),
               tuple(rng.uniform(-0.2, 0.2, 3).round(3)), tensor())
        for _ in range(n))
    return DHRobot(convention, links)


# Up to six joints in both conventions (the random robots): the readable path on
# realistic tables, against Pinocchio. Generic-angle twists are left to the 3-joint test above.
@pytest.mark.parametrize("seed, convention, n", [(3, "modified", 6), (5, "modified", 6),
                                                 (5, "standard", 6), (4, "standard", 5)])
def test_random_six_joint_arms_match_pinocchio(seed, convention, n):
    dh = _six_joint_robot(seed, convention, n)
    assert len({link.joint for link in dh.links}) == 2 or n < 6  # both joint types appear
    robot = _model_from_oracle(dh)
    _compare(robot, _solve(robot), {}, states=3, oracle=dh)


@pytest.mark.parametrize("seed, convention, n", [(5, "modified", 6), (4, "standard", 5)])
def test_big_robots_solve_in_cse_form_by_default_and_match_pinocchio(seed, convention, n):
    # auto form: beyond four joints the model comes from the fast path (temporaries, then results)
    dh = _six_joint_robot(seed, convention, n)
    robot = _model_from_oracle(dh)
    results = solve_robot(exercise(robot, "newton-euler", want=WANT)).results
    assert set(results["cse"]) == {"tau", "M", "C", "G"}
    assert results["cse"]["tau"]["temporaries"]
    _compare(robot, results, {}, states=3, oracle=dh)
