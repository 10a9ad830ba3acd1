"""Real arms typed from the Robotics Toolbox's tables, the seed's exercise 10, and one check.

Typed here (not read from robodyn's exercise files), so a test comparing an exercise file
with these checks the file, the fast path and the printers together. Nothing from robodyn
is imported. ``check_against_oracle`` compares (tau, M, C, G) callables on single states
with Pinocchio.
"""

from __future__ import annotations

import math

import numpy as np

from oracles.pinocchio_dh import (DHLink, DHRobot, coriolis_matrix, gravity_vector,
                                  inverse_dynamics, mass_matrix)

__all__ = ["PUMA", "STANFORD", "E10", "e10_oracle", "states", "check_against_oracle", "TOLERANCE"]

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

# rtb.models.DH.Stanford() (standard DH, joint 3 prismatic), rigid body only.
STANFORD = DHRobot("standard", (
    DHLink("revolute", -np.pi / 2, 0, 0.412, 0, 9.29, (0, 0.0175, -0.1105), np.diag([0.276, 0.255, 0.071])),
    DHLink("revolute", np.pi / 2, 0, 0.154, 0, 5.01, (0, -1.054, 0), np.diag([0.108, 0.018, 0.100])),
    DHLink("prismatic", 0, 0.0203, 0, -np.pi / 2, 4.25, (0, 0, -6.447), np.diag([2.51, 2.51, 0.006])),
    DHLink("revolute", -np.pi / 2, 0, 0, 0, 1.08, (0, 0.092, -0.054), np.diag([0.002, 0.001, 0.001])),
    DHLink("revolute", np.pi / 2, 0, 0, 0, 0.63, (0, 0.566, 0.003), np.diag([0.003, 0.0004, 0])),
    DHLink("revolute", 0, 0, 0, 0, 0.51, (0, 0, 1.554), np.diag([0.013, 0.013, 0.0003])),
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


def states(n: int, count: int, seed: int = 3):
    """(q, qd, qdd), each ``count`` random states of ``n`` joints in [-2, 2]."""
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
