"""Euler-Lagrange dynamics of a DH robot from its Jacobians, step by step.

In: a :class:`~robodyn.solvers.exercise.model.Robot` and its :class:`Kinematics`.
Out: :class:`EulerLagrange` -- the inertia matrix M(q) = Σ m_i J_vᵀ J_v + J_ωᵀ I J_ω (link
frames), the kinetic energy T = ½ q̇ᵀ M q̇, the potential energy U = -Σ m_i p_{C_i}ᵀ g, the
Lagrangian L = T - U and τ_i = d/dt ∂L/∂q̇_i - ∂L/∂q_i (+ the tool wrench, J_eᵀ F), with the
Steps in the order of the source document (its exercise 11). The two halves are
:func:`energies` (M, T, U, L) and :func:`lagrange_equations` (τ), so an exercise that asks
for the energies alone does not pay for the equations.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from robodyn.solvers.unevaluated import plus, times
from robodyn.solvers.robots.drive import tool_wrench_torque
from robodyn.solvers.robots.expansion import expanded_derivative as derivative
from robodyn.solvers.robots.kinematics import Kinematics
from robodyn.solvers.robots.symbols import grouping_symbols
from robodyn.solvers.exercise.model import Robot
from robodyn.solvers.robots.simplify import readable, readable_matrix
from robodyn.solvers.steps import Step, section

__all__ = ["EulerLagrange", "Energies", "euler_lagrange", "energies", "lagrange_equations"]


@dataclass(frozen=True)
class Energies:
    """M (from the Jacobians), T, U and the Lagrangian L = T - U, in readable form."""

    M: sp.ImmutableMatrix
    kinetic_energy: sp.Expr
    potential_energy: sp.Expr
    lagrangian: sp.Expr
    steps: tuple[Step, ...]


@dataclass(frozen=True)
class EulerLagrange:
    """Energies, Lagrangian, M (from the Jacobians) and τ, all in readable form."""

    M: sp.ImmutableMatrix
    kinetic_energy: sp.Expr
    potential_energy: sp.Expr
    lagrangian: sp.Expr
    tau: sp.ImmutableMatrix
    steps: tuple[Step, ...]


def _tidier(robot: Robot):
    """The readable form of an expression or matrix of ``robot``'s dynamics."""
    qd, qdd = robot.qd, robot.qdd
    grouping = grouping_symbols(robot)

    def tidy(x):
        if isinstance(x, sp.MatrixBase):
            return readable_matrix(x, qd, qdd, grouping)
        return readable(x, qd, qdd, grouping)

    return tidy


def euler_lagrange(robot: Robot, kin: Kinematics, detailed: bool = True) -> EulerLagrange:
    """M, T, U, L and τ by the Euler-Lagrange equations (:func:`energies`, then
    :func:`lagrange_equations`).

    ``detailed`` records the substituted forms (Jᵀ J products); without it only results.
    """
    found = energies(robot, kin, detailed)
    tau, steps = lagrange_equations(robot, kin, found, detailed)
    return EulerLagrange(found.M, found.kinetic_energy, found.potential_energy,
                         found.lagrangian, tau, found.steps + steps)


def energies(robot: Robot, kin: Kinematics, detailed: bool = True) -> Energies:
    """M = Σ m_i J_vᵀ J_v + J_ωᵀ I J_ω, T = ½ q̇ᵀ M q̇, U = -Σ m_i p_{C_i}ᵀ g and L = T - U."""
    tidy = _tidier(robot)
    qd = robot.qd
    n = len(robot.links)
    names = kin.names
    steps = [section("el.kinetic")]
    M = sp.zeros(n, n)
    for k, link in enumerate(robot.links):
        term = tidy(link.mass * kin.Jv[k].T * kin.Jv[k])
        M += term
        forms = (times(link.mass, sp.Transpose(kin.Jv[k]), kin.Jv[k]), term) if detailed else (term,)
        steps.append(Step("el.kinetic.translational", {"i": names[k]}, forms))
    for k, link in enumerate(robot.links):
        Jw = kin.Jw_link[k]
        term = tidy(Jw.T * link.inertia * Jw)
        M += term
        forms = (times(sp.Transpose(Jw), link.inertia, Jw), term) if detailed else (term,)
        steps.append(Step("el.kinetic.rotational", {"i": names[k]}, forms))
    M = tidy(M)
    qd_vec = sp.ImmutableMatrix(qd)
    T = tidy((qd_vec.T * M * qd_vec)[0] / 2)
    steps.append(Step("el.kinetic.mass_matrix", {}, (M,)))
    steps.append(Step("el.kinetic.total", {}, (T,)))

    steps.append(section("el.potential"))
    g = robot.gravity
    U = tidy(-sum(((link.mass * kin.com0[k].T * g)[0] for k, link in enumerate(robot.links)), sp.S.Zero))
    display = plus(*[times(-link.mass, sp.Transpose(kin.com0[k]), g) for k, link in enumerate(robot.links)])
    steps.append(Step("el.potential", {}, (display, U) if detailed else (U,)))
    L = tidy(T - U)
    steps.append(Step("el.lagrangian", {}, (sp.Add(T, -U, evaluate=False), L) if detailed else (L,)))
    return Energies(sp.ImmutableMatrix(M), T, U, L, tuple(steps))


def lagrange_equations(robot: Robot, kin: Kinematics, found: Energies,
                       detailed: bool = True) -> tuple[sp.ImmutableMatrix, tuple[Step, ...]]:
    """τ_i = d/dt ∂L/∂q̇_i - ∂L/∂q_i (+ J_eᵀ F) from the energies, and the steps."""
    tidy = _tidier(robot)
    q, qd, qdd = robot.q, robot.qd, robot.qdd
    n = len(robot.links)
    M, U = found.M, found.potential_energy
    qd_vec = sp.ImmutableMatrix(qd)
    steps = [section("el.equations")]
    wrench = tool_wrench_torque(robot, kin)
    wrench = tidy(wrench) if wrench is not None else None
    tool = "e" if robot.tool is not None else str(n + 1)
    if wrench is not None:
        steps.append(Step("el.tool_wrench", {"e": tool}, (wrench,)))
    Mqd = M * qd_vec
    tau = []
    for i in range(n):
        labels = {"i": str(i + 1), "e": tool}
        dL_dqd = tidy(Mqd[i])
        ddt = tidy(sp.Add(*(derivative(Mqd[i], q[j]) * qd[j] + M[i, j] * qdd[j] for j in range(n))))
        dM = M.applyfunc(lambda e: derivative(e, q[i]))
        dL_dq = tidy((qd_vec.T * dM * qd_vec)[0] / 2 - derivative(U, q[i]))
        parts = (ddt, -dL_dq) + ((wrench[i],) if wrench is not None else ())
        tau_i = tidy(sum(parts, sp.S.Zero))
        steps.append(Step("el.dL_dqd", labels, (dL_dqd,)))
        steps.append(Step("el.ddt_dL_dqd", labels, (ddt,)))
        steps.append(Step("el.dL_dq", labels, (dL_dq,)))
        key = "el.tau.wrench" if wrench is not None else "el.tau"
        steps.append(Step(key, labels, (sp.Add(*parts, evaluate=False), tau_i) if detailed else (tau_i,)))
        tau.append(tau_i)
    tau_vec = sp.ImmutableMatrix(tau)
    steps.append(Step("el.result", {}, (tau_vec,)))
    return tau_vec, tuple(steps)
