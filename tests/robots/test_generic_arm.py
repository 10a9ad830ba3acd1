"""The readable path on generic geometry (exercises/robots/rrr-generic-tool.yaml) against
Pinocchio: every length, offset, centre of mass and inertia product symbolic, a 30° twist.

The readable τ, M and G (collected, trig-combined, factored) are given random physical
values and compared with pin.rnea / crba / computeGeneralizedGravity at random states; the
quiet Newton-Euler / Euler-Lagrange cross-check must say the methods agree.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import sympy as sp

from oracles.pinocchio_dh import DHLink, DHRobot, gravity_vector, inverse_dynamics, mass_matrix
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.expressions.numbers import as_sympy
from robodyn.solvers.robots import solve_robot
from robodyn.solvers.robots.symbols import by_name, substitute

FILE = Path(__file__).resolve().parents[2] / "exercises" / "robots" / "rrr-generic-tool.yaml"


@lru_cache(maxsize=1)
def _solved():
    exercise = load_exercise(FILE)
    return exercise, solve_robot(exercise, form="readable")


def _random_values(robot, rng) -> dict:
    """Lengths and offsets in [0.1, 0.5] m, masses in [1, 5] kg, centres of mass within
    0.2 m, inertias diagonally dominant (positive definite, triangle inequality holds)."""
    values = {"g": 9.81}
    for k, link in enumerate(robot.links, start=1):
        values.update({f"a{k}": rng.uniform(0.1, 0.5), f"d{k}": rng.uniform(0.1, 0.5),
                       f"m{k}": rng.uniform(1, 5)})
        values.update({f"{axis}{k}": rng.uniform(-0.2, 0.2) for axis in "xyz"})
        values.update({f"I{axis}{k}": rng.uniform(0.5, 0.6) for axis in ("xx", "yy", "zz")})
        values.update({f"I{axis}{k}": rng.uniform(-0.05, 0.05) for axis in ("xy", "xz", "yz")})
    values.update(ae=rng.uniform(0.05, 0.2), de=rng.uniform(0.05, 0.2))
    return values


def _oracle(robot, named) -> DHRobot:
    def number(x):
        return float(substitute(as_sympy(x), named))

    links = tuple(DHLink(link.joint, number(link.alpha), number(link.a), number(link.d),
                         number(link.theta - link.q), number(link.mass),
                         tuple(number(v) for v in link.com),
                         tuple(tuple(number(link.inertia[i, j]) for j in range(3)) for i in range(3)))
                  for link in robot.links)
    return DHRobot(robot.convention, links, tuple(number(v) for v in robot.gravity))


def test_generic_arm_readable_tau_m_and_g_equal_pinocchio_at_random_states():
    exercise, solution = _solved()
    robot = exercise.problem.robot
    assert solution.results["methods_agree"] is True
    rng = np.random.default_rng(15)
    inputs = (*robot.q, *robot.qd, *robot.qdd)
    for _ in range(2):
        values = _random_values(robot, rng)
        named = by_name({sp.Symbol(name): value for name, value in values.items()})
        # Every parameter gets a value: what is left free is the state.
        assert {s.name for s in solution.results["tau"].free_symbols} \
            <= set(values) | {s.name for s in inputs}
        oracle = _oracle(robot, named)
        tau = sp.lambdify(inputs, substitute(solution.results["tau"], named), "numpy")
        M = sp.lambdify(robot.q, substitute(solution.results["M"], named), "numpy")
        G = sp.lambdify(robot.q, substitute(solution.results["G"], named), "numpy")
        for _ in range(3):
            q, qd, qdd = (rng.uniform(-2, 2, 3) for _ in range(3))
            expected = inverse_dynamics(oracle, q, qd, qdd)
            np.testing.assert_allclose(np.ravel(tau(*q, *qd, *qdd)), expected, rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(np.asarray(M(*q), dtype=float), mass_matrix(oracle, q),
                                       rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(np.ravel(G(*q)), gravity_vector(oracle, q), rtol=1e-9, atol=1e-9)
