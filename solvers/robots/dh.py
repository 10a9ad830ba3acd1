"""Denavit-Hartenberg rows: the homogeneous transform of one row, its parts, frame names.

In: one DH row (alpha, a, d, theta) and the robot's convention. Out: T_i^{i-1} as a 4x4
``ImmutableMatrix``, its rotation and translation, and the frame names "1".."N" (+ "e").

Conventions:
- modified (Craig): T_i^{i-1} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i);
  joint i acts along z_i;
- standard: T_i^{i-1} = RotZ(theta_i) TransZ(d_i) TransX(a_i) RotX(alpha_i); joint i acts
  along z_{i-1}.
The tool frame {e} is one more row of the robot's own convention.
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.exercise.model import Robot

__all__ = ["dh_transform", "rotation", "translation", "frame_names", "dh_rows"]


def dh_transform(convention: str, alpha: sp.Expr, a: sp.Expr, d: sp.Expr,
                 theta: sp.Expr) -> sp.ImmutableMatrix:
    """The homogeneous transform of one DH row.

    >>> dh_transform("modified", 0, 1, 2, 0)[:3, 3].T
    Matrix([[1, 0, 2]])
    """
    ca, sa, ct, st = sp.cos(alpha), sp.sin(alpha), sp.cos(theta), sp.sin(theta)
    if convention == "modified":
        rows = [[ct, -st, 0, a],
                [st * ca, ct * ca, -sa, -sa * d],
                [st * sa, ct * sa, ca, ca * d],
                [0, 0, 0, 1]]
    else:
        rows = [[ct, -st * ca, st * sa, a * ct],
                [st, ct * ca, -ct * sa, a * st],
                [0, sa, ca, d],
                [0, 0, 0, 1]]
    return sp.ImmutableMatrix(rows)


def rotation(T: sp.MatrixBase) -> sp.ImmutableMatrix:
    """The 3x3 rotation block of a homogeneous transform."""
    return sp.ImmutableMatrix(T[:3, :3])


def translation(T: sp.MatrixBase) -> sp.ImmutableMatrix:
    """The 3x1 translation column of a homogeneous transform."""
    return sp.ImmutableMatrix(T[:3, 3])


def dh_rows(robot: Robot) -> list[tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]]:
    """(alpha, a, d, theta) of every link, then of the tool frame if there is one."""
    rows = [(l.alpha, l.a, l.d, l.theta) for l in robot.links]
    if robot.tool is not None:
        t = robot.tool
        rows.append((t.alpha, t.a, t.d, t.theta))
    return rows


def frame_names(robot: Robot) -> tuple[str, ...]:
    """"1".."N", plus "e" when the robot has a tool frame."""
    names = tuple(str(i) for i in range(1, len(robot.links) + 1))
    return names + (("e",) if robot.tool is not None else ())
