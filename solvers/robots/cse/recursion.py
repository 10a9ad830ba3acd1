"""The customized Newton-Euler recursion (Khalil & Dombre, SYMORO) written into a Program.

In: a :class:`~robodyn.solvers.exercise.model.Robot` whose parameters are already numbers or
symbols of the caller's choice, and a :class:`~robodyn.solvers.robots.cse.program.Program`.
Out: :class:`Chain` -- the robot as joint-frame links (:class:`RecursionLink`; not the
exercise model's rigid :class:`~robodyn.solvers.exercise.model.Body`); :meth:`Chain.rne`
writes joint forces τ for given (symbolic) velocities and accelerations into the program.

Each link is described at its joint-frame ORIGIN: mass m, first moments MS = m c and the
inertia J = I_C + m(|c|² 1 - c cᵀ) about the origin. With U = ω̇̃ + ω̃ω̃ (one 3x3 per link,
shared by the child's origin acceleration and the link's own force)

    v̇_child = Rᵀ (v̇ + U p_child),   F = m v̇ + U MS,   N = J ω̇ + ω × (J ω) + MS × v̇,
    f = F + R_c f_c,   n = N + R_c n_c + p_c × (R_c f_c),   τ = n_z (revolute) or f_z,

so the backward pass needs no centre-of-mass cross product. Every component is named on
its own, so a block keeps only what its outputs read (only n_z and the f components the
parent needs survive for τ).

Two consecutive revolute joints with parallel axes (zero twist between them, as Puma joints
2 and 3) are grouped: the second link's rotational quantities come straight from the first
link's parent through RotX(α) RotZ(θ_j + θ_k), with cos(θ_j + θ_k) = c_j c_k - s_j s_k,
the c23 of the textbooks.

Further customizations, each an identity of the recursion (same τ, M, C, G):
- the shoulder (link 1 and the zero-twist links after it) carries its moments along z and
  the first joint's axis only (:mod:`robodyn.solvers.robots.cse.shoulder`);
- a diagonal J (the wrist links) takes Euler's form of ω × Jω, from the products U names;
- forces are carried in units of κ, a parameter of the last link with a force (its F has
  no multiplication by κ), and v̇ in units of λ, the base acceleration's nonzero component
  (g: gravity needs no sines times g); κ p, λ MS, m λ/κ and p/λ are single numbers.
The parameters moved by the base-parameter regrouping are in
:mod:`robodyn.solvers.robots.cse.base_parameters`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import sympy as sp

from robodyn.solvers.robots.cse.program import ZERO3, Program, Vec, add, cross, cross_z, matTvec, \
    matvec, minus, plus, scale, times
from robodyn.solvers.robots.cse.base_parameters import regrouped
from robodyn.solvers.robots.cse.shoulder import dot, projected_moment, shoulder_end, \
    shoulder_levers
from robodyn.solvers.robots.dh import dh_transform
from robodyn.solvers.exercise.model import Robot

__all__ = ["Chain", "RecursionLink"]

HALF = sp.Rational(1, 2)
Z: Vec = (sp.S.Zero, sp.S.Zero, sp.S.One)
Matrix3 = tuple  # three rows of three sympy expressions


@dataclass(frozen=True)
class RecursionLink:
    """One moving link in its joint frame: R, p place it in its parent joint frame.

    ``MS`` (first moments) and ``J`` (inertia) are about the joint-frame origin.
    ``grouped`` is (R, index of the grandparent body or -1 for the base) when this joint is
    parallel to its parent's and both are revolute, so that R = R_parent · RotZ(θ) is one
    rotation RotX(α) RotZ(θ_parent + θ) from the grandparent's frame; None otherwise.
    """

    revolute: bool
    R: Matrix3
    p: Vec
    mass: sp.Expr
    MS: Vec
    J: Matrix3
    grouped: Matrix3 | None = None

    @property
    def massless(self) -> bool:
        return self.mass == 0 and all(e == 0 for row in self.J for e in row)

    @property
    def axial(self) -> bool:
        """Only an inertia J_zz about the joint axis is left (no mass, no first moments):
        the wrist links of most arms after regrouping."""
        return self.mass == 0 and all(e == 0 for e in self.MS) and self.J[2][2] != 0 and \
            all(self.J[i][j] == 0 for i in range(3) for j in range(3) if (i, j) != (2, 2))


def _rows(matrix: sp.MatrixBase) -> Matrix3:
    return tuple(tuple(matrix[i, j] for j in range(3)) for i in range(3))


def _is_rot_z(R: Matrix3) -> bool:
    """True when R is a rotation about z (third row and column e_z): a zero twist."""
    return (R[2][2] == 1 and R[0][2] == 0 and R[1][2] == 0 and R[2][0] == 0 and R[2][1] == 0)


class Chain:
    """The robot as joint-frame bodies, geometry and inertias named once in ``program``."""

    def __init__(self, robot: Robot, program: Program):
        self.program = program
        name = program.name
        standard = robot.convention == "standard"
        self.links: list[RecursionLink] = []
        geometry, raw_inertia = [], []
        previous = None   # the standard row before, whose (alpha, a) ends at this joint
        previous_rot = None   # the previous body's rotation, before naming (for grouping)
        for link in robot.links:
            alpha, a = (previous.alpha, previous.a) if standard and previous else \
                ((0, 0) if standard else (link.alpha, link.a))
            T = dh_transform("modified", alpha, a, link.d, link.theta)
            revolute = link.joint == "revolute"
            trig = {}
            if revolute:
                trig = {sp.cos(link.theta): name(sp.cos(link.theta)),
                        sp.sin(link.theta): name(sp.sin(link.theta))}
            raw = _rows(T.xreplace(trig))
            R = tuple(tuple(name(e) for e in row) for row in raw)
            p = program.vec(T[i, 3] for i in range(3))
            com, inertia = sp.Matrix(link.com), sp.Matrix(link.inertia)
            if standard:   # link data from frame i into joint frame i'
                post = dh_transform("modified", link.alpha, link.a, 0, 0)
                Rp = post[:3, :3]
                com = Rp * com + post[:3, 3]
                inertia = Rp * inertia * Rp.T
            m = link.mass
            J = inertia + m * ((com.T * com)[0, 0] * sp.eye(3) - com * com.T)
            raw_inertia.append([m, m * com, J, T.xreplace({link.theta: 0}) if revolute else T,
                                revolute])
            grouped = None
            if revolute and previous_rot is not None and _is_rot_z(R) and \
                    geometry[-1][0]:
                # R_parent RotZ(θ) with c_j c_k - s_j s_k: the pair's cos(θ_j + θ_k) once.
                grouped = tuple(tuple(name(sp.expand(e)) for e in row)
                                for row in _product(previous_rot, raw))
            geometry.append((revolute, R, p, grouped))
            previous, previous_rot = link, (raw if revolute else None)
        for (revolute, R, p, grouped), (m, MS, J) in zip(geometry, regrouped(raw_inertia)):
            self.links.append(RecursionLink(revolute, R, p, m, program.vec(MS),
                                    tuple(program.vec(J[i, j] for j in range(3))
                                          for i in range(3)), grouped))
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
        self.force_unit = _force_unit(self.links)
        self.numeric_geometry = _numeric_geometry(self.links)

    def rne(self, qa: Sequence[sp.Expr], qb: Sequence[sp.Expr] | None, qdd: Sequence[sp.Expr],
            base_acc: Vec, tool_wrench: bool, first: int = 0) -> list[sp.Expr]:
        """Joint forces of the (polarised) recursion; rows ``first``.. only.

        ``qb`` None means the ordinary recursion with velocities ``qa``; otherwise every
        quadratic velocity term is the symmetric bilinear form of ``qa`` and ``qb`` (so with
        ``qb`` = e_j the result is column j of the Christoffel matrix C).
        """
        name, vec = self.program.name, self.program.vec
        # Forces are carried in units of κ (see _force_unit): f/κ, levers κ p.
        unit = self.force_unit if not tool_wrench or all(e.is_number for e in self.tool_force) \
            else sp.S.One
        same = qb is None
        qb = qa if same else qb
        wa = wb = dw = ZERO3
        # v̇ in units of λ, the base acceleration's first nonzero component (gravity: its
        # sines and cosines times g are not formed); U p/λ, MS λ, m λ take it back.
        lam = next((e for e in base_acc if e != 0), sp.S.One) if self.numeric_geometry \
            else sp.S.One
        lam = lam if lam.is_Number else sp.S.One
        dv = vec(scale(1 / lam, base_acc))
        U = None   # the parent's U; None for the fixed base
        history: list[tuple[Vec, Vec, Vec]] = []   # (wa, wb, dw) per link
        forces: list[tuple[Vec, Vec]] = []
        # The shoulder (see shoulder.py): its links carry n along z and the first axis only.
        shoulder = shoulder_end(self.links) if same else -1
        axes: list[Vec] = [Z]   # the first joint's axis in each shoulder frame
        along: dict[int, tuple[sp.Expr, sp.Expr]] = {}   # shoulder link: (z · N, a · N)
        for k, body in enumerate(self.links):
            R, p = body.R, body.p
            reach = dv if U is None else vec(add(dv, _matvec_named(name, U, scale(1 / lam, p))))
            dv = vec(matTvec(R, reach))
            if body.grouped is not None:
                # Rotational state straight from the grandparent, rate q̇_j + q̇_k.
                g = body.grouped
                pa, pb, pdw = history[k - 2] if k >= 2 else (ZERO3, ZERO3, ZERO3)
                rate_a, rate_b = plus(qa[k - 1], qa[k]), plus(qb[k - 1], qb[k])
                acc = plus(qdd[k - 1], qdd[k])
                wa_in, dw_in = vec(matTvec(g, pa)), matTvec(g, pdw)
                wb_in = wa_in if same else vec(matTvec(g, pb))
            else:
                rate_a, rate_b, acc = qa[k], qb[k], qdd[k]
                wa_in, dw_in = vec(matTvec(R, wa)), matTvec(R, dw)
                wb_in = wa_in if same else vec(matTvec(R, wb))
            if body.revolute:
                wa = vec(add(wa_in, scale(name(rate_a), Z)))
                wb = wa if same else vec(add(wb_in, scale(name(rate_b), Z)))
                spin = scale(name(rate_b), cross_z(wa_in)) if same else scale(HALF, add(
                    scale(name(rate_b), cross_z(wa_in)), scale(name(rate_a), cross_z(wb_in))))
                dw = vec(add(dw_in, spin, scale(name(acc), Z)))
            else:
                wa, wb = wa_in, wb_in
                coriolis = scale(2 * qa[k], cross_z(wa)) if same else \
                    add(scale(qb[k], cross_z(wa)), scale(qa[k], cross_z(wb)))
                dv = vec(add(dv, scale(1 / lam, coriolis), scale(qdd[k] / lam, Z)))
                dw = vec(dw_in)
            history.append((wa, wb, dw))
            U = _u_matrix(name, dw, wa, wb, same)
            if 1 <= k <= shoulder:
                # a_k = R_kᵀ a_{k-1}; a grouped link's R_{k-1} R_k from frame k - 2 (c23).
                axes.append(vec(matTvec(body.grouped, axes[k - 2]) if body.grouped is not None
                                and k >= 2 else matTvec(R, axes[k - 1])))
                rate = name(sum(qa[1:k + 1], sp.S.Zero))
                along[k] = projected_moment(name, body, wa, dw, dv, axes[k], rate, qa[0], lam)
                F = ZERO3 if body.massless or body.axial else _force(name, body, dv, U, unit, lam)
                forces.append((F, None, None))
                continue
            if body.massless:
                forces.append((ZERO3, ZERO3, None))
                continue
            if body.axial:
                parent = history[k - 1] if k else (ZERO3, ZERO3, ZERO3)
                forces.append(_axial_wrench(name, body, wa, wb, dw, parent, same))
                continue
            F = _force(name, body, dv, U, unit, lam)
            N = vec(add(matvec(body.J, dw), _gyroscopic(name, body.J, wa, wb, same),
                        cross(scale(lam, body.MS), dv)))
            forces.append((F, N, None))
        f, n = (scale(1 / unit, self.tool_force), self.tool_moment) if tool_wrench else \
            (ZERO3, ZERO3)
        R = p = None   # the child's placement; None while the child is the tool frame
        carried = ZERO3   # the child's own moment already in this frame (an axial child)
        tau: list[sp.Expr] = [sp.S.Zero] * len(self.links)
        for k in range(len(self.links) - 1, first - 1, -1):
            body = self.links[k]
            F, N, in_parent = forces[k]
            if R is None:   # the tool wrench is already in this frame
                f_in, n_in = f, n
            else:
                f_in = vec(matvec(R, f))
                if k + 1 in along and k in along:   # n is (z · n, a · n) of link k + 1
                    n_in = tuple(m + e for m, e in zip(n, shoulder_levers(
                        scale(unit, p), R, f, axes[k], axes[k + 1])))
                elif k + 1 in along:   # z_0 · R n = a_1 · n
                    n_in = (n[1] + cross(scale(unit, p), f_in)[2],)
                else:
                    n_in = add(matvec(R, n), cross(scale(unit, p), f_in), carried)
            f = vec(add(f_in, F))
            if k in along:
                N_z, N_a = along[k]
                if len(n_in) == 2:
                    n = (name(N_z + n_in[0]), name(N_a + n_in[1]))
                else:   # the shoulder's last link: the child's moment as a vector
                    n_in = vec(n_in)
                    n = (name(N_z + n_in[2]), name(N_a + dot(axes[k], n_in)))
                tau[k] = n[0]
                carried = ZERO3
            elif k + 1 in along and R is not None:   # link 0 below the shoulder: only z · n
                tau[k] = _sum_named(name, n_in[0], N[2])
            elif in_parent is None:
                n = vec(add(n_in, N))
                tau[k] = n[2] if body.revolute else name(unit * f[2])
                carried = ZERO3
            else:   # n = n_in + N, with R N handed to the parent ready-made
                n = vec(n_in)
                tau[k] = _sum_named(name, n[2], N[2])
                carried = in_parent
            R, p = body.R, body.p
        return tau[first:]


def _numeric_geometry(links: list[RecursionLink]) -> bool:
    return all(e.is_number for body in links for e in body.p)


def _force_unit(links: list[RecursionLink]) -> sp.Expr:
    """κ, a number: the backward pass carries f/κ, so that the first force it meets, the
    last link's F = m v̇ + U MS with one parameter set to 1, costs no multiplication
    (the Puma's wrist: F_5 = U e_y instead of MY_5 U e_y). f is only rotated, added and
    crossed with the numeric p (κ p is one number), and τ = κ f_z for a slider. 1 when a
    p is symbolic (κ p would cost products) or the link's parameters are not numbers."""
    if not _numeric_geometry(links):
        return sp.S.One
    for body in reversed(links):
        if body.massless or body.axial:
            continue
        for parameter in (body.mass, *body.MS):
            if parameter != 0:
                return parameter if parameter.is_Number else sp.S.One
    return sp.S.One


def _force(name, body: RecursionLink, dv: Vec, U: Matrix3, unit: sp.Expr, lam: sp.Expr) -> Vec:
    """F/κ = (m λ/κ) (v̇/λ) + U (MS/κ), components named."""
    MS = tuple(e / unit for e in body.MS)
    return tuple(name(e) for e in add(scale(body.mass * lam / unit, dv),
                                      _matvec_named(name, U, MS)))


def _sum_named(name, a: sp.Expr, b: sp.Expr) -> sp.Expr:
    return name(add((a,), (b,))[0])


def _axial_wrench(name, body: RecursionLink, wa: Vec, wb: Vec, dw: Vec,
                  parent: tuple[Vec, Vec, Vec], same: bool) -> tuple[Vec, Vec, Vec]:
    """(F, N, R N) of a link with only J = J_zz z zᵀ: F = 0, N = J_zz (ω_z ω × z + ω̇_z z)
    (its z component gives τ), and R N in the parent's frame without any trigonometry:
    rotations keep cross products, R (ω × z) = (R ω) × (R z) and R ω = ω_parent + q̇ R z,
    so R (ω × z) = ω_parent × a with a = R z, the joint axis in the parent's frame, a
    constant column of RotX(α) RotZ(θ). Polarised: ½ (ω_b,z ω_a,parent + ω_a,z ω_b,parent) × a."""
    zz = body.J[2][2]
    axis = (body.R[0][2], body.R[1][2], body.R[2][2])
    spin_acc = name(times(zz, dw[2]))
    if same:
        turning = scale(name(times(zz, wa[2])), cross(parent[0], axis))
    else:
        turning = scale(HALF * zz, add(scale(wb[2], cross(parent[0], axis)),
                                       scale(wa[2], cross(parent[1], axis))))
    in_parent = tuple(name(e) for e in add(turning, scale(spin_acc, axis)))
    return ZERO3, (sp.S.Zero, sp.S.Zero, spin_acc), in_parent   # only N_z is read here (τ)


def _product(A: Matrix3, B: Matrix3) -> Matrix3:
    return tuple(tuple(sp.Add(*(A[i][k] * B[k][j] for k in range(3))) for j in range(3))
                 for i in range(3))


def _matvec_named(name, U: Matrix3, v: Vec) -> Vec:
    """U v with each used entry of U named (an entry is shared by several products)."""
    return tuple(plus(*(times(name(U[i][j]), v[j]) for j in range(3) if v[j] != 0))
                 for i in range(3))


def _gyroscopic(name, J: Matrix3, wa: Vec, wb: Vec, same: bool) -> Vec:
    """ω × (J ω), or its symmetrised ½(ω_a × J ω_b + ω_b × J ω_a).

    A diagonal J (the wrist links of most arms) takes Euler's form, whose products of ω
    components are the ones U names: (ω × Jω)_x = (J_zz - J_yy) ω_y ω_z, and so on.
    """
    if all(J[i][j] == 0 for i in range(3) for j in range(3) if i != j):
        gyro = []
        for i in range(3):
            j, k = (i + 1) % 3, (i + 2) % 3
            difference = J[k][k] - J[j][j]
            gyro.append(times(difference, _omega_product(name, wa, wb, same, j, k))
                        if difference != 0 else sp.S.Zero)
        return tuple(gyro)
    Jwa = tuple(name(e) for e in matvec(J, wa))
    if same:
        return cross(wa, Jwa)
    return scale(HALF, add(cross(wa, tuple(name(e) for e in matvec(J, wb))), cross(wb, Jwa)))


def _omega_product(name, wa: Vec, wb: Vec, same: bool, i: int, j: int) -> sp.Expr:
    """ω_i ω_j, or ½(a_i b_j + a_j b_i) when polarised, named once."""
    if same:
        return name(times(wa[i], wa[j]))
    return name(times(HALF, plus(times(wa[i], wb[j]), times(wa[j], wb[i]))))


def _u_matrix(name, dw: Vec, wa: Vec, wb: Vec, same: bool) -> Matrix3:
    """U = ω̇̃ + ω̃ω̃, or with ω̃_a ω̃_b symmetrised; products of ω components named once.

    ω̃_a ω̃_b = ω_b ω_aᵀ - (ω_a · ω_b) 1, so its symmetric part has entries
    ½(a_i b_j + a_j b_i) off the diagonal and -(a_j b_j + a_k b_k) on it.
    """
    def prod(i, j):
        return _omega_product(name, wa, wb, same, min(i, j), max(i, j))

    zero = sp.S.Zero
    skew = ((zero, minus(dw[2]), dw[1]), (dw[2], zero, minus(dw[0])),
            (minus(dw[1]), dw[0], zero))
    rows = []
    for i in range(3):
        row = []
        for j in range(3):
            if i == j:
                others = [k for k in range(3) if k != i]
                row.append(minus(plus(prod(others[0], others[0]), prod(others[1], others[1]))))
            else:
                row.append(plus(prod(min(i, j), max(i, j)), skew[i][j]))
        rows.append(tuple(row))
    return tuple(rows)
