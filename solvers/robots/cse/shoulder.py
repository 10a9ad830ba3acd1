"""The shoulder of an arm: links whose moments are needed along two directions only.

In: the :class:`~robodyn.solvers.robots.cse.recursion.RecursionLink` s of a chain whose
first joint is revolute. Out: :func:`shoulder_end` -- the last link of the shoulder -- and
:func:`projected_moment` -- a shoulder link's moment N along z and along the first axis.

Link 0 turns about the fixed axis z_0; a_k is that axis seen in frame k (a_1 = R_1ᵀ z,
a_k = R_kᵀ a_{k-1}). Link 1 and every following revolute link with zero twist (R_k a
rotation about z, so R_kᵀ z = z: the Puma's joints 2 and 3) form the shoulder: there

    ω_k = q̇_0 a_k + r_k z,   r_k = q̇_1 + ... + q̇_k,

and the torques τ_0 .. τ_k read the moment n_k only along z (τ_j = z · n_j, z_j = z_k
inside the shoulder) and along a_k (τ_0 = z_0 · n_0). So each shoulder link carries two
numbers back instead of a vector, and its own moment N = J ω̇ + ω × (J ω) + MS × v̇
needs no full ω × Jω: with b = z × a (so a × ω = -r b and z × ω = q̇_0 b),

    z · (ω × Jω) = (z × ω) · Jω = q̇_0 (b · Jω),   a · (ω × Jω) = (a × ω) · Jω = -r (b · Jω),

one product b · Jω for both (Jω's z component is never formed). An axial link (only J_zz)
has N = J_zz (ω̇_z z + ω_z ω × z), with a · (ω × z) = z · (a × ω) = -r b_z = 0.
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.robots.cse.program import Vec, cross, matTvec, matvec

__all__ = ["shoulder_end", "projected_moment", "shoulder_levers", "dot"]


def _is_rot_z(R) -> bool:
    return R[2][2] == 1 and R[0][2] == 0 and R[1][2] == 0 and R[2][0] == 0 and R[2][1] == 0


def shoulder_end(links) -> int:
    """Index of the shoulder's last link (link 1 and the zero-twist revolute links after
    it, all revolute, the first joint revolute too), or -1 when there is none."""
    if len(links) < 2 or not links[0].revolute:
        return -1
    end = -1
    for k in range(1, len(links)):
        if not links[k].revolute or (k >= 2 and not _is_rot_z(links[k].R)):
            break
        end = k
    return end


def dot(u: Vec, v: Vec) -> sp.Expr:
    """u · v, skipping exact zeros."""
    terms = [a * b for a, b in zip(u, v) if a != 0 and b != 0]
    return sp.Add(*terms) if terms else sp.S.Zero


def projected_moment(name, body, wa: Vec, dw: Vec, dv: Vec, axis: Vec, rate: sp.Expr,
                     first_rate: sp.Expr, unit: sp.Expr = sp.S.One) -> tuple[sp.Expr, sp.Expr]:
    """(z · N, a · N) of shoulder link ``body`` with ω = ``first_rate`` a + ``rate`` z and
    the acceleration ``dv`` in units of ``unit`` (MS × v̇ = (unit MS) × dv)."""
    if body.massless:
        return sp.S.Zero, sp.S.Zero
    if body.axial:
        spin = name(body.J[2][2] * dw[2])
        return spin, name(axis[2] * spin)
    Jw = tuple(name(e) for e in matvec(body.J, wa)[:2])
    u = name(-axis[1] * Jw[0] + axis[0] * Jw[1])      # b · Jω, b = z × a = (-a_y, a_x, 0)
    Jdw = tuple(name(e) for e in matvec(body.J, dw))
    moment = tuple(name(e) for e in cross(tuple(unit * e for e in body.MS), dv))
    along_z = name(Jdw[2] + moment[2] + first_rate * u)
    along_axis = name(dot(axis, Jdw) + dot(axis, moment) - rate * u)
    return along_z, along_axis


def shoulder_levers(p: Vec, R, f: Vec, axis: Vec, child_axis: Vec) -> tuple:
    """(z · (p × R f), a · (p × R f)) for a rotation R about z, from f in the child's frame.

    a · (p × R f) = (Rᵀ (a × p)) · f, and with b = z × a (Rᵀ b = b_child, Rᵀ z = z):
    Rᵀ (a × p) = -p_z b_child + a_z e + (a × p)_z z, e = Rᵀ (z × p); z · (p × R f) = e · f.
    So R f is not formed for the levers (the Puma's shoulder: no rotation at all).
    """
    e = matTvec(R, (-p[1], p[0], sp.S.Zero))
    along_z = dot(e, f)
    child_b = (-child_axis[1], child_axis[0], sp.S.Zero)
    w_z = axis[0] * p[1] - axis[1] * p[0]
    along_axis = -p[2] * dot(child_b, f) + axis[2] * along_z + w_z * f[2]
    return along_z, along_axis
