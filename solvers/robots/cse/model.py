"""Fast symbolic dynamics for big robots: Newton-Euler on a straight-line program.

In: a :class:`~robodyn.solvers.exercise.model.Robot` (modified or standard DH, revolute and prismatic
joints, optional tool and tool wrench) and optional ``values`` {symbol: number}.
Out: :class:`CSEModel` -- τ(q, q̇, q̈), M(q), C(q, q̇), G(q), each a :class:`CSEBlock` of
small assignments plus outputs, for the exporter (:mod:`robodyn.solvers.export`).

How:
- The recursion is the customized Newton-Euler of :mod:`robodyn.solvers.robots.cse.recursion`
  (inertias about the joint-frame origins, base inertial parameters, c23 grouping of
  parallel axes); every intermediate (sines and cosines, ω, ω̇, U, v̇, F, N, f, n
  components) is named by a :class:`~robodyn.solvers.robots.cse.program.Program` as it is made.
- Numeric parameters are made exact Rationals
  (:func:`~robodyn.solvers.robots.symbols.substituted_robot`), so the zeros of a numeric DH table are
  exact zeros and prune terms; they become floats only when code is printed.
- A standard-DH robot is run in its joint frames (frame i' = frame i-1 moved by
  RotZ(θ_i) TransZ(d_i), joint i along z_{i'}), which turns every row into a modified row
  (α_{i-1}, a_{i-1}, d_i, θ_i); link data are carried from frame i into frame i' by
  TransX(a_i) RotX(α_i). One recursion then serves both conventions.
- M column j is Newton-Euler with q̇ = 0, no gravity and q̈ = e_j (only rows i ≥ j are
  computed; M is symmetric). G is τ(q, 0, 0) with gravity alone and the tool wrench's
  torques J_eᵀ w are their own block (the recursion with nothing but the wrench), as in
  :mod:`robodyn.solvers.robots.matrix_form`; the drive train's M_m q̈ + τ_f
  (:mod:`robodyn.solvers.robots.drive`) is added to τ, so
  τ = (M + M_m) q̈ + C q̇ + G + τ_f + J_eᵀ w.
- C is the Christoffel matrix, by the polarised recursion: the velocity torques are
  V(q̇) = Σ_jk Γ_ijk q̇_j q̇_k with Γ_ijk (Christoffel symbols of the first kind) symmetric
  in j, k, so C(q, q̇) e_j = Σ_k Γ_ijk q̇_k = B(q̇, e_j), the symmetric bilinear form with
  B(a, a) = V(a). Running the recursion with two velocities (a, b) and every quadratic
  velocity product symmetrised (ω×Iω -> ½(ω_a×Iω_b + ω_b×Iω_a), ...) computes exactly B.
- τ's block goes through the post-pass :func:`~robodyn.solvers.robots.cse.optimize.optimized`
  (inlining, factoring, shared products, each kept only where it lowers the count).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import Mapping

import sympy as sp

from robodyn.solvers.exercise.model import Robot
from robodyn.solvers.robots.cse.optimize import optimized
from robodyn.solvers.robots.cse.program import ZERO3, CSEBlock, Program
from robodyn.solvers.robots.cse.recursion import Chain
from robodyn.solvers.robots.drive import drive_torque
from robodyn.solvers.robots.symbols import robot_symbols, substituted_robot

__all__ = ["CSEModel", "CSEBlock", "fast_model", "fast_tau"]


@dataclass(frozen=True)
class CSEModel:
    """τ, M, C, G of one robot as straight-line programs over q, q̇, q̈ and ``parameters``
    (the symbols ``values`` left free, sorted by name)."""

    q: tuple[sp.Symbol, ...]
    qd: tuple[sp.Symbol, ...]
    qdd: tuple[sp.Symbol, ...]
    parameters: tuple[sp.Symbol, ...]
    tau: CSEBlock
    M: CSEBlock
    C: CSEBlock
    G: CSEBlock
    tool_wrench_torque: CSEBlock | None = None   # J_eᵀ w; None without a wrench

    @property
    def n(self) -> int:
        return len(self.q)


def _pick_prefix(symbols) -> str:
    names = {s.name for s in symbols}
    prefix = "x"
    while any(name.startswith(prefix) and name[len(prefix):].isdigit() for name in names):
        prefix += "x"
    return prefix


def _prepared(robot: Robot, values) -> tuple[Robot, Chain, tuple, bool]:
    """The substituted robot, its chain, -gravity and whether a tool wrench acts."""
    robot = substituted_robot(robot, values)
    chain = Chain(robot, Program(_pick_prefix(robot_symbols(robot))))
    has_wrench = any(e != 0 for e in (*robot.tool_force, *robot.tool_moment))
    return robot, chain, tuple(-e for e in robot.gravity), has_wrench


def fast_tau(robot: Robot, values: Mapping[sp.Symbol, sp.Expr] = MappingProxyType({})) -> CSEBlock:
    """τ(q, q̇, q̈) alone (gravity, tool wrench and drive train included), as one CSE block."""
    robot, chain, minus_g, has_wrench = _prepared(robot, values)
    tau = _with_drive(robot, chain.rne(robot.qd, None, robot.qdd, minus_g, has_wrench))
    return optimized(chain.program.block(sp.Matrix(tau)))


def _with_drive(robot: Robot, tau: list) -> list:
    """τ of the links plus the drive train's M_m q̈ + τ_f (rotor inertias, friction)."""
    extra = drive_torque(robot)
    return tau if extra is None else [t + e for t, e in zip(tau, extra)]


def fast_model(robot: Robot, values: Mapping[sp.Symbol, sp.Expr] = MappingProxyType({})) -> CSEModel:
    """τ, M, C (Christoffel) and G of ``robot`` with ``values`` baked in; see the module doc."""
    robot, chain, minus_g, has_wrench = _prepared(robot, values)
    program = chain.program
    q, qd, qdd = robot.q, robot.qd, robot.qdd
    n = len(q)
    inputs = set(q) | set(qd) | set(qdd)
    zeros = [sp.S.Zero] * n

    tau = _with_drive(robot, chain.rne(qd, None, qdd, minus_g, has_wrench))
    G = chain.rne(zeros, None, zeros, minus_g, False)
    wrench = chain.rne(zeros, None, zeros, ZERO3, True) if has_wrench else None
    M = sp.zeros(n, n)
    for j in range(n):
        unit = [sp.S.One if i == j else sp.S.Zero for i in range(n)]
        column = chain.rne(zeros, None, unit, ZERO3, False, first=j)
        for i, entry in enumerate(column, start=j):
            M[i, j] = M[j, i] = entry
    C = sp.zeros(n, n)
    for j in range(n):
        unit = [sp.S.One if i == j else sp.S.Zero for i in range(n)]
        C[:, j] = sp.Matrix(chain.rne(qd, unit, zeros, ZERO3, False))
    blocks = [optimized(program.block(sp.Matrix(tau))), program.block(M), program.block(C),
              program.block(sp.Matrix(G))]
    wrench_block = program.block(sp.Matrix(wrench)) if wrench is not None else None
    present = [block for block in blocks + [wrench_block] if block]
    free = set().union(*(block.symbols_read() for block in present))
    temps = {temp for block in present for temp, _ in block.assignments}
    parameters = tuple(sorted((s for s in free - inputs - temps),
                              key=lambda s: s.name))
    return CSEModel(q, qd, qdd, parameters, *blocks, tool_wrench_torque=wrench_block)
