"""Random numeric DH robots and joint states for property tests.

In: hypothesis draws (or a numpy Generator for states). Out: `DHRobot` values with
physically valid mass properties (positive masses, symmetric positive semi-definite
inertias that satisfy the triangle inequality) and q, qd, qdd arrays.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import strategies as st

from oracles.pinocchio_dh import CONVENTIONS, DHLink, DHRobot

__all__ = ["dh_robots", "dh_links", "dh_tools", "inertia_tensors", "rotations", "random_states",
           "STANDARD_GRAVITY"]

STANDARD_GRAVITY = (0.0, 0.0, -9.81)

# Textbook tables mostly use these twists; random reals cover the general case.
SPECIAL_ANGLES = (0.0, math.pi / 2, -math.pi / 2, math.pi)


def _reals(low: float, high: float) -> st.SearchStrategy[float]:
    return st.floats(low, high, allow_nan=False, allow_infinity=False)


def _lengths() -> st.SearchStrategy[float]:
    """A length in [-1, 1], exactly zero about a third of the time (as in real DH tables)."""
    return st.one_of(st.just(0.0), _reals(-1.0, 1.0), _reals(-1.0, 1.0))


def _angles() -> st.SearchStrategy[float]:
    return st.one_of(st.sampled_from(SPECIAL_ANGLES), _reals(-math.pi, math.pi))


@st.composite
def rotations(draw) -> np.ndarray:
    """A rotation matrix from a random unit quaternion (w, x, y, z)."""
    quaternion = np.array([draw(_reals(-1.0, 1.0)) for _ in range(4)])
    norm = np.linalg.norm(quaternion)
    if norm < 1e-3:
        return np.eye(3)
    w, x, y, z = quaternion / norm
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


@st.composite
def inertia_tensors(draw, mass: float) -> tuple[tuple[float, ...], ...]:
    """A 3x3 inertia about the centre of mass, R diag(I1, I2, I3) R^T.

    The principal moments come from second moments of a mass distribution,
    s_k = integral of x_k^2 dm >= 0, so I1 = s_y + s_z etc. obey the triangle inequality
    (I1 + I2 >= I3) by construction.
    """
    spread = [draw(_reals(0.0, 0.1)) * mass for _ in range(3)]
    principal = np.diag([spread[1] + spread[2], spread[0] + spread[2], spread[0] + spread[1]])
    rotation = draw(rotations())
    tensor = rotation @ principal @ rotation.T
    tensor = (tensor + tensor.T) / 2
    return tuple(tuple(float(v) for v in row) for row in tensor)


@st.composite
def dh_links(draw, joint: str | None = None) -> DHLink:
    """One random DH row with mass properties; revolute four times out of five."""
    if joint is None:
        joint = draw(st.sampled_from(("revolute",) * 4 + ("prismatic",)))
    mass = draw(_reals(0.1, 5.0))
    offset = st.one_of(st.just(0.0), _reals(-math.pi, math.pi))
    return DHLink(
        joint=joint,
        alpha=draw(_angles()),
        a=draw(_lengths()),
        d=draw(_lengths()),
        theta=draw(offset if joint == "revolute" else _angles()),
        mass=mass,
        com=tuple(draw(_reals(-0.5, 0.5)) for _ in range(3)),
        inertia=draw(inertia_tensors(mass)),
    )


@st.composite
def dh_robots(draw, min_joints: int = 1, max_joints: int = 6,
              conventions: tuple[str, ...] = CONVENTIONS) -> DHRobot:
    """A random serial DH robot with min_joints..max_joints links, in one of `conventions`,
    under standard gravity or a random gravity vector."""
    n_joints = draw(st.integers(min_joints, max_joints))
    gravity = draw(st.one_of(
        st.just(STANDARD_GRAVITY),
        st.tuples(_reals(-10.0, 10.0), _reals(-10.0, 10.0), _reals(-10.0, 10.0)),
    ))
    return DHRobot(
        convention=draw(st.sampled_from(conventions)),
        links=tuple(draw(dh_links()) for _ in range(n_joints)),
        gravity=gravity,
    )


def dh_tools() -> st.SearchStrategy[tuple[float, float, float, float]]:
    """A fixed tool row (alpha, a, d, theta) after the last link."""
    return st.tuples(_angles(), _lengths(), _lengths(), _angles())


def random_states(n_joints: int, rng: np.random.Generator
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, qd, qdd): q uniform in [-pi, pi], qd and qdd uniform in [-2, 2]."""
    q = rng.uniform(-math.pi, math.pi, n_joints)
    qd = rng.uniform(-2.0, 2.0, n_joints)
    qdd = rng.uniform(-2.0, 2.0, n_joints)
    return q, qd, qdd
