"""Base inertial parameters: what a joint cannot feel moves onto the link before it.

In: per link [m, MS, J, T, revolute] -- mass, first moments and inertia about the link's
joint-frame origin, T its placement in the parent's joint frame. Out: (m, MS, J) per link
after Khalil & Dombre's regrouping, for :mod:`robodyn.solvers.robots.cse.recursion`.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["regrouped"]


def regrouped(links: list) -> list[tuple[sp.Expr, sp.Matrix, sp.Matrix]]:
    """(m, MS, J) per link after moving what a joint cannot feel onto the link before it.

    ``links`` holds [m, MS, J, T, revolute] per link, about its joint-frame origin, T the
    placement in the parent's joint frame. A revolute joint about z cannot feel a part of
    its link that is symmetric about z and has no inertia about z -- mass m, first moment
    (0, 0, MS_z), inertia diag(J_yy, J_yy, 0) --, and a prismatic joint cannot feel the
    link's inertia J: that part moves with the parent link, so it is carried into the
    parent's frame and added to its parameters (Khalil & Dombre's base inertial
    parameters). What reaches the fixed base is dropped. Kinetic and potential energy are
    unchanged as functions of (q, q̇), hence τ, M, C and G are too; the links' own
    parameters get zeros (m, MS_z, J_yy of every revolute link), which prune the recursion.
    """
    links = [list(link) for link in links]
    out = [None] * len(links)
    for k in range(len(links) - 1, -1, -1):
        m, MS, J, T, revolute = links[k]
        if revolute:
            moved_m, moved_MS = m, sp.Matrix([0, 0, MS[2]])
            moved_J = sp.diag(J[1, 1], J[1, 1], 0)
            out[k] = (sp.S.Zero, sp.Matrix([MS[0], MS[1], 0]), J - moved_J)
        else:
            moved_m, moved_MS, moved_J = sp.S.Zero, sp.zeros(3, 1), J
            out[k] = (m, MS, sp.zeros(3, 3))
        if k == 0:
            continue
        # The moved part in the parent's frame: rotation R, origin shift p.
        R, p = T[:3, :3], T[:3, 3]
        s = R * moved_MS
        J_parent = R * moved_J * R.T + 2 * (s.T * p)[0, 0] * sp.eye(3) - s * p.T - p * s.T \
            + moved_m * ((p.T * p)[0, 0] * sp.eye(3) - p * p.T)
        parent = links[k - 1]
        parent[0] = parent[0] + moved_m
        parent[1] = parent[1] + s + moved_m * p
        parent[2] = (parent[2] + J_parent).applyfunc(sp.expand)
    return out
