"""A loaded exercise's arm as Pinocchio's plain floats (values put in), and its state.

Reads robodyn's exercise model only for the numbers the file gives (the DH rows, masses,
centres of mass, inertias, tool and wrench); every dynamics computation stays Pinocchio's.
"""

from __future__ import annotations

import numpy as np

from oracles.pinocchio_dh import DHLink, DHRobot
from robodyn.solvers.expressions.numbers import as_sympy
from robodyn.solvers.robots.symbols import by_name, substitute

__all__ = ["oracle_of", "armature_of", "state_of"]


def _float(x, named) -> float:
    return float(substitute(as_sympy(x), named))


def oracle_of(exercise):
    """(DHRobot, tool tuple or None, f, n) of a loaded exercise, its values put in."""
    problem = exercise.problem
    robot, named = problem.robot, by_name(problem.values)
    links = []
    for link in robot.links:
        theta = link.theta - link.q if link.joint == "revolute" else link.theta
        d = link.d - link.q if link.joint == "prismatic" else link.d
        links.append(DHLink(link.joint, _float(link.alpha, named), _float(link.a, named),
                            _float(d, named), _float(theta, named), _float(link.mass, named),
                            tuple(_float(v, named) for v in link.com),
                            tuple(tuple(_float(link.inertia[i, j], named) for j in range(3))
                                  for i in range(3))))
    dh = DHRobot(robot.convention, tuple(links), tuple(_float(v, named) for v in robot.gravity))
    tool = None if robot.tool is None else tuple(
        _float(getattr(robot.tool, k), named) for k in ("alpha", "a", "d", "theta"))
    f = np.array([_float(v, named) for v in robot.tool_force])
    n = np.array([_float(v, named) for v in robot.tool_moment])
    return dh, tool, f, n


def armature_of(exercise) -> np.ndarray:
    named = by_name(exercise.problem.values)
    return np.array([_float(link.motor.ratio ** 2 * link.motor.inertia, named) if link.motor else 0.0
                     for link in exercise.problem.robot.links])


def state_of(exercise):
    s = exercise.problem.state
    return tuple(np.array([float(v) for v in part]) for part in (s.q, s.qd, s.qdd))
