"""The quiet cross-check: the other method's τ in exact polynomial arithmetic, against the shown τ.

In: a robot, its :class:`~robodyn.solvers.robots.kinematics.Kinematics`, the links' τ that
the solution shows (readable, by Newton-Euler or by Euler-Lagrange, the tool wrench's torques
included) and the tool wrench's torques J_eᵀ w (or None). Out: :func:`methods_agree` --
whether the other method gives the same τ, exactly.

The other method is computed in the ring of :class:`~robodyn.solvers.robots.trig_zero.
TrigPolynomials` (sines and cosines of single angles as generators, rational coefficients):
:func:`newton_euler_tau` runs the recursion of :mod:`~robodyn.solvers.robots.newton_euler`
(both conventions, both joint kinds), :func:`euler_lagrange_tau` the equations of
:mod:`~robodyn.solvers.robots.euler_lagrange` (M from the Jacobians, the Christoffel terms
by derivatives in the ring, ∂U/∂q). The shown τ is read into the same ring and the
difference reduced modulo s² + c² = 1: zero exactly when the two agree for every state and
parameter (the proof is in :mod:`~robodyn.solvers.robots.trig_zero`). Nothing is
simplified into readable form on the quiet side, which is what the quiet method cost
before: the shown method is still checked against a complete, independent derivation.

When an expression is outside the ring reading (a float, an angle offset such as π/6), the
caller computes the other method with sympy as before (:class:`Unreadable`).
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.exercise.model import Robot
from robodyn.solvers.robots.dh import rotation, translation
from robodyn.solvers.robots.kinematics import Kinematics
from robodyn.solvers.robots.trig_zero import TrigPolynomials, Unreadable

__all__ = ["methods_agree", "newton_euler_tau", "euler_lagrange_tau", "Unreadable"]


def _ring_of(robot: Robot, kin: Kinematics, extra) -> TrigPolynomials:
    """The ring in which every quantity of both methods can be read."""
    exprs = [*kin.link_T, *kin.Jv, *kin.Jw_link, *kin.com0, robot.gravity, robot.tool_force,
             robot.tool_moment, *robot.qd, *robot.qdd, *robot.q]
    for link in robot.links:
        exprs += [link.mass, link.com, link.inertia]
    return TrigPolynomials.of([*exprs, *extra])


def methods_agree(robot: Robot, kin: Kinematics, shown_tau: sp.MatrixBase, shown: str,
                  wrench: sp.MatrixBase | None) -> bool:
    """Whether the method not shown (``shown`` is "newton-euler" or "euler-lagrange") gives
    ``shown_tau`` exactly; raises Unreadable when the ring cannot hold the robot."""
    extra = [shown_tau] + ([wrench] if wrench is not None else [])
    ring = _ring_of(robot, kin, extra)
    if shown == "newton-euler":
        other = euler_lagrange_tau(ring, robot, kin, wrench)
    else:
        other = newton_euler_tau(ring, robot, kin)
    return all(not ring.reduced_terms(ring.read(t) - o) for t, o in zip(shown_tau, other))


# ------------------------------------------------------------------ 3-vectors in the ring

def _vector(ring, v) -> tuple:
    return tuple(ring.read(e) for e in v)


def _matrix(ring, m) -> tuple:
    return tuple(tuple(ring.read(m[i, j]) for j in range(m.cols)) for i in range(m.rows))


def _add(*vectors) -> tuple:
    return tuple(sum(parts[1:], parts[0]) for parts in zip(*vectors))


def _scale(k, v) -> tuple:
    return tuple(k * e for e in v)


def _cross(u, v) -> tuple:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _apply(m, v) -> tuple:
    return tuple(row[0] * v[0] + row[1] * v[1] + row[2] * v[2] for row in m)


def _transpose(m) -> tuple:
    return tuple(zip(*m))


def _dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


# ------------------------------------------------------------------ Newton-Euler

def newton_euler_tau(ring: TrigPolynomials, robot: Robot, kin: Kinematics) -> list:
    """τ (ring elements) by the recursion of :func:`~robodyn.solvers.robots.newton_euler.
    newton_euler`: Craig's for modified DH, Luh-Walker-Paul's for standard DH."""
    r = ring.ring
    zero = (r.zero, r.zero, r.zero)
    z = (r.zero, r.zero, r.one)
    standard = robot.convention == "standard"
    frames = [(_matrix(ring, rotation(T)), _vector(ring, translation(T))) for T in kin.link_T]
    w, wd, vd = zero, zero, _scale(-1, _vector(ring, robot.gravity))
    forces, moments = [], []
    for k, link in enumerate(robot.links):
        R, P = frames[k]
        Rt = _transpose(R)
        qd, qdd = ring.read(link.qd), ring.read(link.qdd)
        revolute = link.joint == "revolute"
        if standard:
            pstar = _apply(Rt, P)
            if revolute:
                w_new = _apply(Rt, _add(w, _scale(qd, z)))
                wd_new = _apply(Rt, _add(wd, _cross(w, _scale(qd, z)), _scale(qdd, z)))
                vd_new = _add(_cross(wd_new, pstar), _cross(w_new, _cross(w_new, pstar)), _apply(Rt, vd))
            else:
                w_new, wd_new = _apply(Rt, w), _apply(Rt, wd)
                vd_new = _add(_apply(Rt, _add(vd, _scale(qdd, z))), _cross(wd_new, pstar),
                              _scale(2, _cross(w_new, _apply(Rt, _scale(qd, z)))),
                              _cross(w_new, _cross(w_new, pstar)))
        elif revolute:
            w_new = _add(_apply(Rt, w), _scale(qd, z))
            wd_new = _add(_apply(Rt, wd), _cross(_apply(Rt, w), _scale(qd, z)), _scale(qdd, z))
            vd_new = _apply(Rt, _add(_cross(wd, P), _cross(w, _cross(w, P)), vd))
        else:
            w_new, wd_new = _apply(Rt, w), _apply(Rt, wd)
            vd_new = _add(_apply(Rt, _add(vd, _cross(wd, P), _cross(w, _cross(w, P)))),
                          _scale(2, _cross(w_new, _scale(qd, z))), _scale(qdd, z))
        w, wd, vd = w_new, wd_new, vd_new
        c, inertia, m = _vector(ring, link.com), _matrix(ring, link.inertia), ring.read(link.mass)
        vc = _add(_cross(wd, c), _cross(w, _cross(w, c)), vd)
        forces.append(_scale(m, vc))
        moments.append(_add(_apply(inertia, wd), _cross(w, _apply(inertia, w))))
    inward = _inward_standard if standard else _inward_modified
    return inward(ring, robot, frames, forces, moments, z)


def _inward_modified(ring, robot, frames, forces, moments, z) -> list:
    """f_i = R f_{i+1} + F_i; n_i = N_i + R n_{i+1} + p_C × F_i + p_{i+1} × R f_{i+1}."""
    n_links = len(robot.links)
    f, n = _vector(ring, robot.tool_force), _vector(ring, robot.tool_moment)
    identity = _matrix(ring, sp.eye(3))
    tau = [None] * n_links
    for k in reversed(range(n_links)):
        R, P = frames[k + 1] if k + 1 < len(frames) else (identity, (ring.ring.zero,) * 3)
        c = _vector(ring, robot.links[k].com)
        Rf = _apply(R, f)
        f, n = (_add(Rf, forces[k]),
                _add(moments[k], _apply(R, n), _cross(c, forces[k]), _cross(P, Rf)))
        tau[k] = _dot(n if robot.links[k].joint == "revolute" else f, z)
    return tau


def _inward_standard(ring, robot, frames, forces, moments, z) -> list:
    """n_i = R n_{i+1} + p*_i × R f_{i+1} + (p*_i + r_i) × F_i + N_i, about O_{i-1}."""
    n_links = len(robot.links)
    if len(frames) > n_links:
        Re, Pe = frames[n_links]
    else:
        Re, Pe = _matrix(ring, sp.eye(3)), (ring.ring.zero,) * 3
    force, moment = _vector(ring, robot.tool_force), _vector(ring, robot.tool_moment)
    f = _apply(Re, force)
    n = _add(_apply(Re, moment), _cross(Pe, _apply(Re, force)))
    R = _matrix(ring, sp.eye(3))
    tau = [None] * n_links
    for k in reversed(range(n_links)):
        Ri, Pi = frames[k]
        Rit = _transpose(Ri)
        pstar = _apply(Rit, Pi)
        c = _vector(ring, robot.links[k].com)
        Rf = _apply(R, f)
        f, n = (_add(Rf, forces[k]),
                _add(_apply(R, n), _cross(pstar, Rf), _cross(_add(pstar, c), forces[k]), moments[k]))
        axis = _apply(Rit, z)
        tau[k] = _dot(n if robot.links[k].joint == "revolute" else f, axis)
        R = Ri
    return tau


# ------------------------------------------------------------------ Euler-Lagrange

def euler_lagrange_tau(ring: TrigPolynomials, robot: Robot, kin: Kinematics,
                       wrench: sp.MatrixBase | None) -> list:
    """τ (ring elements) by :func:`~robodyn.solvers.robots.euler_lagrange.lagrange_equations`:
    M = Σ m Jvᵀ Jv + Jωᵀ I Jω, τ_i = d/dt ∂L/∂q̇_i - ∂L/∂q_i + (J_eᵀ w)_i with
    L = ½ q̇ᵀ M q̇ - U, U = -Σ m p_Cᵀ g."""
    r = ring.ring
    n = len(robot.links)
    M = [[r.zero] * n for _ in range(n)]
    U = r.zero
    g = _vector(ring, robot.gravity)
    for k, link in enumerate(robot.links):
        m = ring.read(link.mass)
        Jv, Jw, inertia = _matrix(ring, kin.Jv[k]), _matrix(ring, kin.Jw_link[k]), _matrix(ring, link.inertia)
        Jv_cols, Jw_cols = _transpose(Jv), _transpose(Jw)
        I_Jw = [_apply(inertia, col) for col in Jw_cols]
        for i in range(n):
            for j in range(i, n):
                entry = m * _dot(Jv_cols[i], Jv_cols[j]) + _dot(Jw_cols[i], I_Jw[j])
                M[i][j] = M[i][j] + entry
        U = U - m * _dot(_vector(ring, kin.com0[k]), g)
    for i in range(n):
        for j in range(i):
            M[i][j] = M[j][i]
    q = robot.q
    qd = [ring.read(v) for v in robot.qd]
    qdd = [ring.read(v) for v in robot.qdd]
    # L = ½ q̇ᵀ M q̇ - U: with p_i = ∂L/∂q̇_i = Σ_j M_ij q̇_j, d/dt p_i = Σ_j M_ij q̈_j +
    # Σ_k ∂_k p_i q̇_k and ∂L/∂q_i = ½ ∂_i (q̇ᵀ p) - ∂_i U: the Christoffel sum, written with
    # n² + n derivatives instead of n³.
    momenta = [sum((M[i][j] * qd[j] for j in range(1, n)), M[i][0] * qd[0]) for i in range(n)]
    twice_kinetic = sum((qd[i] * momenta[i] for i in range(1, n)), qd[0] * momenta[0])
    tau = []
    for i in range(n):
        t = ring.derivative(U, q[i]) - ring.derivative(twice_kinetic, q[i]) / 2
        for j in range(n):
            t = t + M[i][j] * qdd[j] + ring.derivative(momenta[i], q[j]) * qd[j]
        if wrench is not None:
            t = t + ring.read(wrench[i])
        tau.append(t)
    return tau
