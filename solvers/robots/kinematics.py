"""Forward kinematics and Jacobians of a DH robot, with their worked steps.

In: a :class:`~robodyn.solvers.exercise.model.Robot` (modified or standard DH).
Out: :class:`Kinematics` -- the link transforms T_i^{i-1} (and T_e^N), the transforms to the
base T_i^0, the centres of mass p_{C_i}^0, the joint axes and origins in the base, and the
Jacobians J_v (of each centre of mass), J_ω (base frame) and J_ω^{C_i} (link frame);
:func:`kinematics_steps` records them as the source document shows them.

The DH rows themselves (both conventions, the tool row) are :mod:`~robodyn.solvers.robots.dh`.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from robodyn.solvers.unevaluated import Degrees, times
from robodyn.solvers.exercise.model import Robot
from robodyn.solvers.robots.dh import dh_rows, dh_transform, frame_names, rotation, translation
from robodyn.solvers.robots.simplify import simplify_trig
from robodyn.solvers.steps import Step, section

__all__ = ["Kinematics", "forward_kinematics", "angular_jacobian", "kinematics_steps"]


def _tidy(matrix: sp.MatrixBase, grouping=()) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix(matrix.rows, matrix.cols,
                              [simplify_trig(e, grouping) for e in matrix])


@dataclass(frozen=True)
class Kinematics:
    """Everything position-level about a robot; tuples are indexed by link (0 = link 1).

    ``link_T[k]`` is T_{k+1}^{k} (the tool's T_e^N last, if any); ``T0[k]`` is T_{k+1}^0;
    ``axes0[k]`` and ``origins0[k]`` are joint k+1's axis and a point on it, base frame;
    ``Jv[k]`` is the 3xN Jacobian of p_{C_{k+1}}^0, ``Jw[k]`` of link k+1's angular
    velocity (base frame) and ``Jw_link[k]`` the same in link k+1's frame.
    """

    names: tuple[str, ...]
    link_T: tuple[sp.ImmutableMatrix, ...]
    T0: tuple[sp.ImmutableMatrix, ...]
    com0: tuple[sp.ImmutableMatrix, ...]
    axes0: tuple[sp.ImmutableMatrix, ...]
    origins0: tuple[sp.ImmutableMatrix, ...]
    Jv: tuple[sp.ImmutableMatrix, ...]
    Jw: tuple[sp.ImmutableMatrix, ...]
    Jw_link: tuple[sp.ImmutableMatrix, ...]


def angular_jacobian(robot: Robot, axes0, last: int) -> sp.ImmutableMatrix:
    """J_ω (base frame) of a frame moved by joints 1..last+1: column j is joint j+1's axis
    if that joint is revolute and j <= last, zero otherwise (3xN)."""
    return sp.ImmutableMatrix.hstack(*[
        axes0[j] if j <= last and link.joint == "revolute" else sp.zeros(3, 1)
        for j, link in enumerate(robot.links)])


def forward_kinematics(robot: Robot) -> Kinematics:
    """Transforms, centres of mass and Jacobians of ``robot`` (entries trig-simplified)."""
    link_T = tuple(dh_transform(robot.convention, *row) for row in dh_rows(robot))
    T0, current = [], sp.eye(4)
    for T in link_T:
        current = _tidy(current * T)
        T0.append(current)
    n = len(robot.links)
    q = robot.q
    com0 = tuple(_tidy(rotation(T0[k]) * robot.links[k].com + translation(T0[k])) for k in range(n))
    if robot.convention == "modified":
        frames = T0[:n]
    else:
        frames = [sp.ImmutableMatrix(sp.eye(4))] + T0[:n - 1]
    axes0 = tuple(sp.ImmutableMatrix(F[:3, 2]) for F in frames)
    origins0 = tuple(translation(F) for F in frames)
    Jv, Jw, Jw_link = [], [], []
    for k in range(n):
        Jv.append(_tidy(com0[k].jacobian(sp.Matrix(q))))
        Jw_k = angular_jacobian(robot, axes0, k)
        Jw.append(Jw_k)
        Jw_link.append(_tidy(rotation(T0[k]).T * Jw_k))
    return Kinematics(frame_names(robot), link_T, tuple(T0), com0, axes0, origins0,
                      tuple(Jv), tuple(Jw), tuple(Jw_link))


def _homogeneous(v: sp.MatrixBase) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix([*v, 1])


def _in_degrees(angle: sp.Expr) -> sp.Basic:
    """A constant angle as the table wrote it (-90°); a joint variable stays as it is."""
    if angle.free_symbols or angle == 0:
        return angle
    return Degrees(sp.nsimplify(angle * 180 / sp.pi))


def kinematics_steps(robot: Robot, kin: Kinematics, jacobians: bool = True,
                     detailed: bool = True, kinematics: bool = True) -> list[Step]:
    """The kinematics as the source shows it: DH table, T_i^{i-1}, products, p_{C_i}^0, J.

    ``kinematics`` records the DH table, the link transforms and their products;
    ``jacobians`` the centres of mass and the Jacobians. With ``detailed`` false (big
    robots) only results are recorded, no substituted forms.
    """
    steps = []
    if kinematics:
        steps += _transform_steps(robot, kin, detailed)
    if jacobians:
        steps.append(section("robot.jacobians"))
        for k, link in enumerate(robot.links):
            name = kin.names[k]
            forms = ((times(kin.T0[k], _homogeneous(link.com)), _homogeneous(kin.com0[k]))
                     if detailed else (_homogeneous(kin.com0[k]),))
            steps.append(Step("kin.com", {"i": name}, forms))
        for k in range(len(robot.links)):
            steps.append(Step("kin.jv", {"i": kin.names[k]}, (kin.Jv[k],)))
        for k in range(len(robot.links)):
            steps.append(Step("kin.jw", {"i": kin.names[k]}, (kin.Jw[k],)))
        for k in range(len(robot.links)):
            R = rotation(kin.T0[k])
            forms = ((times(sp.Transpose(R), kin.Jw[k]), kin.Jw_link[k])
                     if detailed else (kin.Jw_link[k],))
            steps.append(Step("kin.jw_link", {"i": kin.names[k]}, forms))
    return steps


def _transform_steps(robot: Robot, kin: Kinematics, detailed: bool) -> list[Step]:
    """The DH table, each T_i^{i-1} and the products T_i^0."""
    convention = robot.convention
    steps = [section("robot.kinematics")]
    shown = _in_degrees if robot.angles == "degrees" else (lambda angle: angle)
    table = [(shown(alpha), a, d, shown(theta)) for alpha, a, d, theta in dh_rows(robot)]
    steps.append(Step(f"kin.dh_table.{convention}",
                      data={"rows": tuple((name, *row) for name, row in zip(kin.names, table))}))
    parents = ("0",) + kin.names[:-1]
    for name, parent, T in zip(kin.names, parents, kin.link_T):
        steps.append(Step(f"kin.link_transform.{convention}", {"i": name, "p": parent}, (T,)))
    for k in range(1, len(kin.names)):
        name, parent = kin.names[k], kin.names[k - 1]
        forms = ((times(kin.T0[k - 1], kin.link_T[k]), kin.T0[k]) if detailed else (kin.T0[k],))
        steps.append(Step("kin.compose", {"i": name, "p": parent}, forms))
    steps.append(Step("kin.done"))
    return steps
