"""The matrix form M(q) q̈ + C(q, q̇) q̇ + G(q) (+ J_eᵀ w) = τ, and the skew-symmetry of Ṁ - 2C.

In: the links' τ (Nx1, linear in q̈ and quadratic in q̇, with the tool wrench's torques
J_eᵀ w when there is one), that J_eᵀ w, and optionally M (e.g. from the Jacobians).
This is the matrix form of the equations of motion (the module was ``factorization.py``).

Out: :class:`Factorization` -- M (∂τ/∂q̈ when not given), C by Christoffel symbols
C_kj = Σ_i ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j - ∂M_ij/∂q_k) q̇_i, G = τ(q, 0, 0) with w = 0
(gravity alone: the wrench term is its own result), Ṁ, Ṁ - 2C and whether it is
skew-symmetric (proved exactly with :func:`~robodyn.solvers.robots.trig_zero.identically_zero`),
with their Steps. The model's formula names every extra term the robot has (rotor
inertias, friction: :mod:`~robodyn.solvers.robots.drive`).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from robodyn.solvers.exercise.model import Robot
from robodyn.solvers.robots.drive import model_key
from robodyn.solvers.robots.expansion import expand_collected, expanded_derivative
from robodyn.solvers.robots.simplify import readable_matrix
from robodyn.solvers.robots.trig_zero import identically_zero
from robodyn.solvers.steps import Step, section

__all__ = ["Factorization", "factorize", "christoffel_C", "mass_matrix_rate", "mass_matrix_from_tau"]


@dataclass(frozen=True)
class Factorization:
    """M, C, G and, when the skew-symmetry was asked for, Ṁ, Ṁ - 2C and the verdict."""

    M: sp.ImmutableMatrix
    C: sp.ImmutableMatrix
    G: sp.ImmutableMatrix
    Mdot: sp.ImmutableMatrix | None
    Mdot_minus_2C: sp.ImmutableMatrix | None
    skew_symmetric: bool | None
    steps: tuple[Step, ...]


def mass_matrix_from_tau(tau: sp.MatrixBase, qdd) -> sp.ImmutableMatrix:
    """M_ij = ∂τ_i/∂q̈_j (τ is linear in q̈): the terms of q̈_j in τ_i's expansion, read off
    in sparse polynomial arithmetic (sympy's ``diff`` walks every factored coefficient)."""
    rows = []
    for t in tau:
        collected = expand_collected(t, frozenset(qdd))
        if collected is None or not set(collected) <= {sp.S.One, *qdd}:
            rows.append([sp.diff(t, a) for a in qdd])
        else:
            rows.append([sp.Add(*collected.get(a, ())) for a in qdd])
    return sp.ImmutableMatrix(rows)


def _derivatives(M: sp.MatrixBase, variable, derivative) -> sp.MatrixBase:
    if derivative is sp.diff:
        return sp.diff(M, variable)
    return M.applyfunc(lambda e: derivative(e, variable))


def mass_matrix_rate(M: sp.MatrixBase, q, qd, derivative=sp.diff) -> sp.ImmutableMatrix:
    """Ṁ = Σ_i ∂M/∂q_i q̇_i (``derivative(expr, q_i)``: sympy's ``diff`` or an equal one)."""
    return sp.ImmutableMatrix(sum((_derivatives(M, qi, derivative) * vi for qi, vi in zip(q, qd)),
                                  sp.zeros(*M.shape)))


def christoffel_C(M: sp.MatrixBase, q, qd, derivative=sp.diff) -> sp.ImmutableMatrix:
    """The Christoffel C(q, q̇): C_kj = Σ_i c_ijk q̇_i, c_ijk = ½(∂_i M_kj + ∂_j M_ki - ∂_k M_ij)."""
    n = len(q)
    dM = [_derivatives(M, qi, derivative) for qi in q]   # dM[i][k, j] = ∂M_kj/∂q_i

    def entry(k, j):
        return sum(((dM[i][k, j] + dM[j][k, i] - dM[k][i, j]) * qd[i] for i in range(n)),
                   sp.S.Zero) / 2

    return sp.ImmutableMatrix(n, n, entry)


def factorize(robot: Robot, tau: sp.MatrixBase, M: sp.MatrixBase | None = None,
              grouping=(), matrices: bool = True, skew_symmetry: bool = True,
              wrench: sp.MatrixBase | None = None) -> Factorization:
    """M, C, G, Ṁ, Ṁ - 2C of ``robot`` given its links' τ (and M if already known), in
    readable form; ``wrench`` (J_eᵀ w, part of ``tau``) is kept out of G.

    ``matrices`` records the steps of M, C and G; ``skew_symmetry`` computes Ṁ and Ṁ - 2C,
    decides the skew-symmetry and records those steps (else the three are None).
    """
    q, qd, qdd = robot.q, robot.qd, robot.qdd

    def tidy(x):
        return readable_matrix(x, qd, qdd, grouping)

    M = tidy(M if M is not None else mass_matrix_from_tau(tau, qdd))
    at_rest = {s: 0 for s in (*qd, *qdd)}
    rest = sp.ImmutableMatrix(tau).xreplace(at_rest)
    G = tidy(rest - wrench if wrench is not None else rest)
    # derivatives of the readable M in sparse polynomial arithmetic: equal to sympy's, and
    # tidy() brings any equal expression to the same readable form
    C = tidy(christoffel_C(M, q, qd, expanded_derivative))
    steps = [section("fact")]
    if matrices:
        steps += [Step(model_key(robot, "fact.model"), {}, ()), Step("fact.M.links" if robot.has_motor else "fact.M", {}, (M,)),
                  Step("fact.C", {}, (C,)),
                  Step("fact.G.wrench" if wrench is not None else "fact.G", {}, (G,))]
    Mdot = S = skew = None
    if skew_symmetry:
        n = len(q)
        Mdot = tidy(mass_matrix_rate(M, q, qd, expanded_derivative))
        S = tidy(Mdot - 2 * C)
        skew = all(identically_zero(S[i, j] + S[j, i]) for i in range(n) for j in range(i, n))
        steps += [Step("fact.Mdot", {}, (Mdot,)), Step("fact.Mdot_minus_2C", {}, (S,)),
                  Step("fact.skew.holds" if skew else "fact.skew.fails", {}, ())]
    return Factorization(M, C, G, Mdot, S, skew, tuple(steps))
