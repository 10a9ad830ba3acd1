"""Fast symbolic dynamics for big robots: Newton-Euler on a straight-line program.

In: a :class:`~robodyn.solvers.model.Robot` (modified or standard DH, revolute and prismatic
joints, optional tool and tool wrench) and optional ``values`` {symbol: number}.
Out: :class:`CSEModel` -- τ(q, q̇, q̈), M(q), C(q, q̇), G(q), each a :class:`CSEBlock` of
small assignments plus outputs, for the exporter (:mod:`robodyn.solvers.codegen`).

How:
- Every intermediate of the recursion (sines and cosines, ω, ω̇, v̇, F, N, f, n components)
  is named by a :class:`~robodyn.solvers.cse_algebra.Program` as soon as it is made.
- Numeric parameters are made exact Rationals, so the zeros of a numeric DH table are
  exact zeros and prune terms; they become floats only when code is printed.
- A standard-DH robot is run in its joint frames (frame i' = frame i-1 moved by
  RotZ(θ_i) TransZ(d_i), joint i along z_{i'}), which turns every row into a modified row
  (α_{i-1}, a_{i-1}, d_i, θ_i); link data are carried from frame i into frame i' by
  TransX(a_i) RotX(α_i). One recursion then serves both conventions.
- M column j is Newton-Euler with q̇ = 0, no gravity and q̈ = e_j (only rows i ≥ j are
  computed; M is symmetric). G is τ(q, 0, 0) with gravity and the tool wrench, as in
  :mod:`robodyn.solvers.factorization`, so τ = M q̈ + C q̇ + G.
- C is the Christoffel matrix, by the polarised recursion: the velocity torques are
  V(q̇) = Σ_jk Γ_ijk q̇_j q̇_k with Γ_ijk (Christoffel symbols of the first kind) symmetric
  in j, k, so C(q, q̇) e_j = Σ_k Γ_ijk q̇_k = B(q̇, e_j), the symmetric bilinear form with
  B(a, a) = V(a). Running the recursion with two velocities (a, b) and every quadratic
  velocity product symmetrised (ω×Iω -> ½(ω_a×Iω_b + ω_b×Iω_a), ...) computes exactly B.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from types import MappingProxyType
from typing import Mapping, Sequence

import sympy as sp

from robodyn.solvers.cse_algebra import (ZERO3, CSEBlock, Program, Vec, add, cross, cross_z,
                                         matTvec, matvec, scale)
from robodyn.solvers.kinematics import dh_transform
from robodyn.solvers.model import Robot

__all__ = ["CSEModel", "CSEBlock", "fast_model", "fast_tau", "exact_values"]

HALF = sp.Rational(1, 2)
Z: Vec = (sp.S.Zero, sp.S.Zero, sp.S.One)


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

    @property
    def n(self) -> int:
        return len(self.q)


@dataclass(frozen=True)
class _Body:
    """One moving link in its joint frame: R, p place it in its parent joint frame."""

    revolute: bool
    R: tuple[tuple[sp.Expr, ...], ...]
    p: Vec
    mass: sp.Expr
    com: Vec
    inertia: tuple[tuple[sp.Expr, ...], ...]


def exact_values(values: Mapping[sp.Symbol, object]) -> dict[sp.Symbol, sp.Expr]:
    """``values`` with floats made exact Rationals of their shortest decimal (0.4318 -> 2159/5000)."""
    return {symbol: _exact(value) for symbol, value in values.items()}


def _exact(value) -> sp.Expr:
    if isinstance(value, float):
        return sp.Rational(repr(value))
    value = value if isinstance(value, sp.Basic) else sp.Integer(value)
    floats = {f: sp.Rational(repr(float(f))) for f in value.atoms(sp.Float)}
    return value.xreplace(floats) if floats else value


def _rows(matrix: sp.MatrixBase) -> tuple[tuple[sp.Expr, ...], ...]:
    return tuple(tuple(matrix[i, j] for j in range(3)) for i in range(3))


def _pick_prefix(symbols) -> str:
    names = {s.name for s in symbols}
    prefix = "x"
    while any(name.startswith(prefix) and name[len(prefix):].isdigit() for name in names):
        prefix += "x"
    return prefix


class _Chain:
    """The robot as joint-frame bodies, geometry named once in the shared program."""

    def __init__(self, robot: Robot, program: Program):
        self.program = program
        name = program.name
        standard = robot.convention == "standard"
        self.bodies: list[_Body] = []
        previous = None   # the standard row before, whose (alpha, a) ends at this joint
        for link in robot.links:
            alpha, a = (previous.alpha, previous.a) if standard and previous else \
                ((0, 0) if standard else (link.alpha, link.a))
            T = dh_transform("modified", alpha, a, link.d, link.theta)
            trig = {}
            if link.joint == "revolute":
                trig = {sp.cos(link.theta): name(sp.cos(link.theta)),
                        sp.sin(link.theta): name(sp.sin(link.theta))}
            R = tuple(tuple(name(T[i, j].xreplace(trig)) for j in range(3)) for i in range(3))
            p = program.vec(T[i, 3] for i in range(3))
            com, inertia = tuple(link.com), _rows(link.inertia)
            if standard:   # link data from frame i into joint frame i'
                post = dh_transform("modified", link.alpha, link.a, 0, 0)
                Rp = post[:3, :3]
                com = tuple(Rp * sp.Matrix(com) + post[:3, 3])
                inertia = _rows(Rp * link.inertia * Rp.T)
            self.bodies.append(_Body(link.joint == "revolute", R, p, link.mass,
                                     program.vec(com), tuple(program.vec(r) for r in inertia)))
            previous = link
        # The tool frame seen from the last joint frame.
        if standard:
            last = robot.links[-1]
            Te = dh_transform("modified", last.alpha, last.a, 0, 0)
            if robot.tool is not None:
                t = robot.tool
                Te = Te * dh_transform("standard", t.alpha, t.a, t.d, t.theta)
        elif robot.tool is not None:
            t = robot.tool
            Te = dh_transform("modified", t.alpha, t.a, t.d, t.theta)
        else:
            Te = sp.eye(4)
        Re = _rows(Te)
        pe = tuple(Te[i, 3] for i in range(3))
        f_tool, n_tool = tuple(robot.tool_force), tuple(robot.tool_moment)
        f_last = matvec(Re, f_tool)
        self.tool_force = program.vec(f_last)
        self.tool_moment = program.vec(add(matvec(Re, n_tool), cross(pe, f_last)))

    def rne(self, qa: Sequence[sp.Expr], qb: Sequence[sp.Expr] | None, qdd: Sequence[sp.Expr],
            base_acc: Vec, tool_wrench: bool, first: int = 0) -> list[sp.Expr]:
        """Joint forces of the (polarised) recursion; rows ``first``.. only.

        ``qb`` None means the ordinary recursion with velocities ``qa``; otherwise every
        quadratic velocity term is the symmetric bilinear form of ``qa`` and ``qb``.
        """
        name, vec = self.program.name, self.program.vec
        same = qb is None
        qb = qa if same else qb
        wa = wb = dw = ZERO3
        dv = vec(base_acc)
        forces: list[tuple[Vec, Vec]] = []
        for k, body in enumerate(self.bodies):
            R, p = body.R, body.p
            # Origin acceleration from the parent's motion (Craig 6.47), then rotated.
            dv = vec(matTvec(R, vec(add(cross(dw, p), _centripetal(vec, wa, wb, p, same), dv))))
            wa_in = vec(matTvec(R, wa))
            wb_in = wa_in if same else vec(matTvec(R, wb))
            dw = matTvec(R, dw)
            if body.revolute:
                wa = vec(add(wa_in, scale(qa[k], Z)))
                wb = wa if same else vec(add(wb_in, scale(qb[k], Z)))
                spin = scale(qb[k], cross_z(wa_in)) if same else \
                    scale(HALF, add(scale(qb[k], cross_z(wa_in)), scale(qa[k], cross_z(wb_in))))
                dw = vec(add(dw, spin, scale(qdd[k], Z)))
            else:
                wa, wb = wa_in, wb_in
                coriolis = scale(2 * qa[k], cross_z(wa)) if same else \
                    add(scale(qb[k], cross_z(wa)), scale(qa[k], cross_z(wb)))
                dv = vec(add(dv, coriolis, scale(qdd[k], Z)))
                dw = vec(dw)
            if body.mass == 0 and all(e == 0 for row in body.inertia for e in row):
                forces.append((ZERO3, ZERO3))
                continue
            c, I = body.com, body.inertia
            dvc = add(cross(dw, c), _centripetal(vec, wa, wb, c, same), dv)
            F = vec(scale(body.mass, dvc))
            Iwa = vec(matvec(I, wa))
            gyro = cross(wa, Iwa) if same else \
                scale(HALF, add(cross(wa, vec(matvec(I, wb))), cross(wb, Iwa)))
            N = vec(add(matvec(I, dw), gyro))
            forces.append((F, N))
        f, n = (self.tool_force, self.tool_moment) if tool_wrench else (ZERO3, ZERO3)
        R = p = None   # the child's placement; None while the child is the tool frame
        tau: list[sp.Expr] = [sp.S.Zero] * len(self.bodies)
        for k in range(len(self.bodies) - 1, first - 1, -1):
            body = self.bodies[k]
            F, N = forces[k]
            if R is None:   # the tool wrench is already in this frame
                f_in, n_in = f, n
            else:
                f_in = vec(matvec(R, f))
                n_in = add(matvec(R, n), cross(p, f_in))
            f = vec(add(f_in, F))
            n = vec(add(n_in, N, cross(body.com, F)))
            tau[k] = n[2] if body.revolute else f[2]
            R, p = body.R, body.p
        return tau[first:]


def _centripetal(vec, wa: Vec, wb: Vec, r: Vec, same: bool) -> Vec:
    """ω×(ω×r), or its polarisation ½(ω_a×(ω_b×r) + ω_b×(ω_a×r)); ``vec`` names the inner
    products, which both outer components use."""
    if same:
        return cross(wa, vec(cross(wa, r)))
    return scale(HALF, add(cross(wa, vec(cross(wb, r))), cross(wb, vec(cross(wa, r)))))


def _substituted(robot: Robot, values: Mapping[sp.Symbol, sp.Expr]) -> Robot:
    """``robot`` with ``values`` put in (matched by name) and every float made exact."""
    by_name = {getattr(k, "name", str(k)): v for k, v in exact_values(values).items()}

    def put(x):
        if not isinstance(x, sp.Basic):
            return x
        x = _exact(x)
        mapping = {s: by_name[s.name] for s in x.free_symbols if s.name in by_name}
        return x.xreplace(mapping) if mapping else x

    links = tuple(replace(link, **{f.name: put(getattr(link, f.name))
                                   for f in fields(link) if f.name not in ("joint", "q")})
                  for link in robot.links)
    tool = None if robot.tool is None else replace(
        robot.tool, **{f.name: put(getattr(robot.tool, f.name)) for f in fields(robot.tool)})
    return replace(robot, links=links, tool=tool, gravity=put(robot.gravity),
                   tool_force=put(robot.tool_force), tool_moment=put(robot.tool_moment))


def _prepared(robot: Robot, values) -> tuple[Robot, _Chain, tuple, bool]:
    """The substituted robot, its chain, -gravity and whether a tool wrench acts."""
    robot = _substituted(robot, values)
    every = set(robot.q) | set(robot.qd) | set(robot.qdd)
    every |= set(robot.gravity.free_symbols) | robot.tool_force.free_symbols | \
        robot.tool_moment.free_symbols
    for link in robot.links:
        for part in (link.alpha, link.a, link.d, link.theta, link.mass, link.com, link.inertia):
            every |= part.free_symbols
    if robot.tool is not None:
        for part in (robot.tool.alpha, robot.tool.a, robot.tool.d, robot.tool.theta):
            every |= part.free_symbols
    chain = _Chain(robot, Program(_pick_prefix(every)))
    has_wrench = any(e != 0 for e in (*robot.tool_force, *robot.tool_moment))
    return robot, chain, tuple(-e for e in robot.gravity), has_wrench


def fast_tau(robot: Robot, values: Mapping[sp.Symbol, sp.Expr] = MappingProxyType({})) -> CSEBlock:
    """τ(q, q̇, q̈) alone (gravity and tool wrench included), as one CSE block."""
    robot, chain, minus_g, has_wrench = _prepared(robot, values)
    tau = chain.rne(robot.qd, None, robot.qdd, minus_g, has_wrench)
    return chain.program.block(sp.Matrix(tau))


def fast_model(robot: Robot, values: Mapping[sp.Symbol, sp.Expr] = MappingProxyType({})) -> CSEModel:
    """τ, M, C (Christoffel) and G of ``robot`` with ``values`` baked in; see the module doc."""
    robot, chain, minus_g, has_wrench = _prepared(robot, values)
    program = chain.program
    q, qd, qdd = robot.q, robot.qd, robot.qdd
    n = len(q)
    inputs = set(q) | set(qd) | set(qdd)
    zeros = [sp.S.Zero] * n

    tau = chain.rne(qd, None, qdd, minus_g, has_wrench)
    G = chain.rne(zeros, None, zeros, minus_g, has_wrench)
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
    blocks = [program.block(sp.Matrix(tau)), program.block(M), program.block(C),
              program.block(sp.Matrix(G))]
    free = set()
    for block in blocks:
        free |= block.outputs.free_symbols
        for _, expr in block.assignments:
            free |= expr.free_symbols
    parameters = tuple(sorted((s for s in free - inputs if not program.is_temp(s)),
                              key=lambda s: s.name))
    return CSEModel(q, qd, qdd, parameters, *blocks)
