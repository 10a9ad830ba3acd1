"""Recursive Newton-Euler inverse dynamics of a DH robot, step by step.

In: a :class:`~robodyn.solvers.exercise.model.Robot` and its :class:`Kinematics`.
Out: :class:`NewtonEuler` -- the joint forces/torques τ (Nx1) and every intermediate term,
plus the Steps of the outward and inward iterations in the source document's order.

- modified DH: Craig's formulation (the source's): link i's frame sits at joint i, so the
  outward pass uses R_i^{i+1} and p_{i+1}^i, and prismatic joints add
  2 ω_{i+1} × ḋ_{i+1} z + d̈_{i+1} z;
- standard DH: the Luh-Walker-Paul formulation: frame i sits at the far end of link i,
  joint i acts along z_{i-1}, p*_i = O_i - O_{i-1} in frame i, and n_i is the moment about
  O_{i-1}.

The base accelerates upwards: v̇_0 = -gravity. The tool wrench (what the tool exerts on the
environment, tool frame) starts the inward pass. Each pass has one function per convention
(``_outward_modified`` / ``_outward_standard``, ``_inward_modified`` / ``_inward_standard``);
:func:`newton_euler` runs the two in order.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import sympy as sp

from robodyn.solvers.unevaluated import cross, plus, times
from robodyn.solvers.robots.dh import rotation, translation
from robodyn.solvers.robots.kinematics import Kinematics
from robodyn.solvers.robots.symbols import grouping_symbols
from robodyn.solvers.exercise.model import Robot
from robodyn.solvers.robots.simplify import combine_trig, readable
from robodyn.solvers.steps import Step, section

__all__ = ["NewtonEuler", "newton_euler"]

Z = sp.ImmutableMatrix([0, 0, 1])
ZERO = sp.ImmutableMatrix([0, 0, 0])


@dataclass(frozen=True)
class NewtonEuler:
    """τ and the recursion's terms; tuples indexed by link (0 = link 1), in link frames."""

    tau: sp.ImmutableMatrix
    omega: tuple[sp.ImmutableMatrix, ...]
    omega_dot: tuple[sp.ImmutableMatrix, ...]
    v_dot: tuple[sp.ImmutableMatrix, ...]
    vc_dot: tuple[sp.ImmutableMatrix, ...]
    F: tuple[sp.ImmutableMatrix, ...]
    N: tuple[sp.ImmutableMatrix, ...]
    f: tuple[sp.ImmutableMatrix, ...]
    n: tuple[sp.ImmutableMatrix | None, ...]
    steps: tuple[Step, ...]


def _vec(expr) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix(expr)


def _mul(A: sp.MatrixBase, B: sp.MatrixBase) -> sp.ImmutableMatrix:
    """A B with each entry one ``Add`` of the products, as sympy's own product writes it.

    sympy's matrix product asks ``0 * a == 0`` of every entry a (to guard against infinities),
    which runs the assumptions system over the recursion's large expressions."""
    rows = [[A[i, k] for k in range(A.cols)] for i in range(A.rows)]
    cols = [[B[k, j] for k in range(B.rows)] for j in range(B.cols)]
    return sp.ImmutableMatrix(A.rows, B.cols, [
        sp.Add(*[a * b for a, b in zip(row, col) if a != 0 and b != 0])
        for row in rows for col in cols])


class _Recorder:
    """Computes a vector, tidies it and records the Step (substituted form if detailed)."""

    def __init__(self, tidy: Callable[[sp.MatrixBase], sp.ImmutableMatrix], detailed: bool):
        self.tidy, self.detailed, self.steps = tidy, detailed, []

    def __call__(self, key: str, labels: dict, display, value) -> sp.ImmutableMatrix:
        result = self.tidy(value)
        self.steps.append(Step(key, labels, (display, result) if self.detailed else (result,)))
        return result


def newton_euler(robot: Robot, kin: Kinematics, detailed: bool = True) -> NewtonEuler:
    """Inverse dynamics τ(q, q̇, q̈) by the recursive Newton-Euler equations.

    ``detailed`` records the substituted forms (and tidies every intermediate vector);
    without it (big robots) only results are recorded and tidying waits until τ.
    """
    grouping = grouping_symbols(robot)
    qd, qdd = robot.qd, robot.qdd

    def tidy(v):
        if not detailed:
            # Expanding each term (and merging angle sums) keeps big robots' terms from
            # swelling into nested products; readable forms wait until tau.
            return sp.ImmutableMatrix(v.rows, v.cols, [combine_trig(e) for e in v])
        return sp.ImmutableMatrix(v.rows, v.cols, [readable(e, qd, qdd, grouping) for e in v])

    rec = _Recorder(tidy, detailed)
    tool = "e" if robot.tool is not None else str(len(robot.links) + 1)
    rec.steps.append(section("ne.outward"))
    for key, value in (("omega", ZERO), ("omegadot", ZERO), ("vdot", _vec(-robot.gravity)),
                       ("force", robot.tool_force), ("moment", robot.tool_moment)):
        rec.steps.append(Step(f"ne.initial.{key}", {"e": tool}, (value,)))
    standard = robot.convention == "standard"
    outward = (_outward_standard if standard else _outward_modified)(robot, kin, rec)
    rec.steps.append(section("ne.inward"))
    inward = _inward_standard if standard else _inward_modified
    f_all, n_all, tau = inward(robot, kin, rec, outward.F, outward.N, tool)
    tau_vec = sp.ImmutableMatrix([readable(t, qd, qdd, grouping) for t in tau])
    rec.steps.append(Step("ne.result", {}, (tau_vec,)))
    return NewtonEuler(tau_vec, tuple(outward.omega), tuple(outward.omega_dot),
                       tuple(outward.v_dot), tuple(outward.vc_dot), tuple(outward.F),
                       tuple(outward.N), tuple(f_all), tuple(n_all), tuple(rec.steps))


@dataclass
class _Outward:
    """The outward pass's terms per link, in link frames, as they are made."""

    omega: list = field(default_factory=list)
    omega_dot: list = field(default_factory=list)
    v_dot: list = field(default_factory=list)
    vc_dot: list = field(default_factory=list)
    F: list = field(default_factory=list)
    N: list = field(default_factory=list)

    def record(self, rec: _Recorder, prefix: str, labels: dict, link, w, wd, vd) -> None:
        """Record link ``link``'s ω, ω̇, v̇ and make v̇_C, F = m v̇_C, N = I ω̇ + ω × I ω."""
        c, I = link.com, link.inertia
        vc = rec(f"{prefix}.outward.vcdot", labels,
                 plus(cross(wd, c), cross(w, cross(w, c)), vd),
                 wd.cross(c) + w.cross(w.cross(c)) + vd)
        F = rec(f"{prefix}.outward.force", labels, times(link.mass, vc), link.mass * vc)
        N = rec(f"{prefix}.outward.moment", labels,
                plus(times(I, wd), cross(w, times(I, w))), _mul(I, wd) + w.cross(_mul(I, w)))
        for terms, value in ((self.omega, w), (self.omega_dot, wd), (self.v_dot, vd),
                             (self.vc_dot, vc), (self.F, F), (self.N, N)):
            terms.append(value)


def _labels(kin: Kinematics, k: int) -> dict:
    return {"i": kin.names[k], "p": "0" if k == 0 else kin.names[k - 1]}


def _link_frame(kin: Kinematics, k: int) -> tuple:
    """(R, Rᵀ, p) of link k's transform T_k^{k-1}: what both outward passes start from."""
    R = rotation(kin.link_T[k])
    return R, R.T, translation(kin.link_T[k])


def _outward_modified(robot: Robot, kin: Kinematics, rec: _Recorder) -> _Outward:
    """Craig: ω_{i+1} = R ω_i (+ θ̇ z), ω̇_{i+1}, v̇_{i+1} = R (ω̇ × p + ω × (ω × p) + v̇_i)
    (+ 2 ω × ḋ z + d̈ z for a prismatic joint), R = R_{i+1}^i transposed, p = p_{i+1}^i."""
    out = _Outward()
    w, wd, vd = ZERO, ZERO, _vec(-robot.gravity)
    for k, link in enumerate(robot.links):
        labels, kind, q_d, q_dd = _labels(kin, k), link.joint, link.qd, link.qdd
        R, Rt, P = _link_frame(kin, k)
        if kind == "revolute":
            w_new = rec(f"ne.outward.omega.{kind}", labels,
                        plus(times(sp.Transpose(R), w), times(q_d, Z)), _mul(Rt, w) + q_d * Z)
            wd_new = rec(f"ne.outward.omegadot.{kind}", labels,
                         plus(times(sp.Transpose(R), wd), cross(times(sp.Transpose(R), w), times(q_d, Z)),
                              times(q_dd, Z)),
                         _mul(Rt, wd) + _mul(Rt, w).cross(q_d * Z) + q_dd * Z)
            vd_new = rec(f"ne.outward.vdot.{kind}", labels,
                         times(sp.Transpose(R), plus(cross(wd, P), cross(w, cross(w, P)), vd)),
                         _mul(Rt, wd.cross(P) + w.cross(w.cross(P)) + vd))
        else:
            w_new = rec(f"ne.outward.omega.{kind}", labels, times(sp.Transpose(R), w), _mul(Rt, w))
            wd_new = rec(f"ne.outward.omegadot.{kind}", labels, times(sp.Transpose(R), wd), _mul(Rt, wd))
            vd_new = rec(f"ne.outward.vdot.{kind}", labels,
                         plus(times(sp.Transpose(R), plus(vd, cross(wd, P), cross(w, cross(w, P)))),
                              times(2, cross(w_new, times(q_d, Z))), times(q_dd, Z)),
                         _mul(Rt, vd + wd.cross(P) + w.cross(w.cross(P)))
                         + 2 * w_new.cross(q_d * Z) + q_dd * Z)
        w, wd, vd = w_new, wd_new, vd_new
        out.record(rec, "ne", labels, link, w, wd, vd)
    return out


def _outward_standard(robot: Robot, kin: Kinematics, rec: _Recorder) -> _Outward:
    """Luh-Walker-Paul: ω_i = Rᵀ (ω_{i-1} + θ̇ z), v̇_i = ω̇_i × p* + ω_i × (ω_i × p*) + Rᵀ v̇_{i-1}
    (prismatic: + Rᵀ d̈ z + 2 ω_i × Rᵀ ḋ z), p*_i = O_i - O_{i-1} in frame i."""
    out = _Outward()
    w, wd, vd = ZERO, ZERO, _vec(-robot.gravity)
    for k, link in enumerate(robot.links):
        labels, kind, q_d, q_dd = _labels(kin, k), link.joint, link.qd, link.qdd
        R, Rt, P = _link_frame(kin, k)
        pstar = _mul(Rt, P)
        if kind == "revolute":
            w_new = rec(f"ne.std.outward.omega.{kind}", labels,
                        times(sp.Transpose(R), plus(w, times(q_d, Z))), _mul(Rt, w + q_d * Z))
            wd_new = rec(f"ne.std.outward.omegadot.{kind}", labels,
                         times(sp.Transpose(R), plus(wd, cross(w, times(q_d, Z)), times(q_dd, Z))),
                         _mul(Rt, wd + w.cross(q_d * Z) + q_dd * Z))
            vd_new = rec(f"ne.std.outward.vdot.{kind}", labels,
                         plus(cross(wd_new, pstar), cross(w_new, cross(w_new, pstar)),
                              times(sp.Transpose(R), vd)),
                         wd_new.cross(pstar) + w_new.cross(w_new.cross(pstar)) + _mul(Rt, vd))
        else:
            w_new = rec(f"ne.std.outward.omega.{kind}", labels, times(sp.Transpose(R), w), _mul(Rt, w))
            wd_new = rec(f"ne.std.outward.omegadot.{kind}", labels, times(sp.Transpose(R), wd), _mul(Rt, wd))
            vd_new = rec(f"ne.std.outward.vdot.{kind}", labels,
                         plus(times(sp.Transpose(R), plus(vd, times(q_dd, Z))), cross(wd_new, pstar),
                              times(2, cross(w_new, times(sp.Transpose(R), times(q_d, Z)))),
                              cross(w_new, cross(w_new, pstar))),
                         _mul(Rt, vd + q_dd * Z) + wd_new.cross(pstar)
                         + 2 * w_new.cross(_mul(Rt, q_d * Z)) + w_new.cross(w_new.cross(pstar)))
        w, wd, vd = w_new, wd_new, vd_new
        out.record(rec, "ne.std", labels, link, w, wd, vd)
    return out


def _child_transform(kin: Kinematics, k: int) -> sp.ImmutableMatrix:
    """T_{i+1}^i for link index k (the tool's, or identity past the last link)."""
    if k + 1 < len(kin.link_T):
        return kin.link_T[k + 1]
    return sp.ImmutableMatrix(sp.eye(4))


def _inward_modified(robot, kin, rec, F_all, N_all, tool):
    """Craig: f_i = R f_{i+1} + F_i; n_i = N_i + R n_{i+1} + p_C × F_i + p_{i+1} × R f_{i+1}."""
    n_links = len(robot.links)
    names = kin.names
    f_child, n_child = _vec(robot.tool_force), _vec(robot.tool_moment)
    f_all, n_all, tau = [None] * n_links, [None] * n_links, [None] * n_links
    for k in reversed(range(n_links)):
        link = robot.links[k]
        i = names[k]
        child = tool if k == n_links - 1 else names[k + 1]
        labels = {"i": i, "c": child}
        Tc = _child_transform(kin, k)
        R, P = rotation(Tc), translation(Tc)
        f = rec("ne.inward.force", labels, plus(times(R, f_child), F_all[k]), _mul(R, f_child) + F_all[k])
        needs_moment = link.joint == "revolute" or k > 0
        if needs_moment:
            n = rec("ne.inward.moment", labels,
                    plus(N_all[k], times(R, n_child), cross(link.com, F_all[k]), cross(P, times(R, f_child))),
                    N_all[k] + _mul(R, n_child) + link.com.cross(F_all[k]) + P.cross(_mul(R, f_child)))
        else:
            n = None
            rec.steps.append(Step("ne.inward.moment_not_needed", labels))
        if link.joint == "revolute":
            t = _mul(n.T, Z)[0]
            rec.steps.append(Step("ne.inward.tau.revolute", labels,
                                  (times(sp.Transpose(n), Z), t) if rec.detailed else (t,)))
        else:
            t = _mul(f.T, Z)[0]
            rec.steps.append(Step("ne.inward.tau.prismatic", labels,
                                  (times(sp.Transpose(f), Z), t) if rec.detailed else (t,)))
        f_all[k], n_all[k], tau[k] = f, n, t
        f_child, n_child = f, n if n is not None else n_child
    return f_all, n_all, tau


def _inward_standard(robot, kin, rec, F_all, N_all, tool):
    """Luh-Walker-Paul: n_i = R n_{i+1} + p*_i × R f_{i+1} + (p*_i + r_i) × F_i + N_i."""
    n_links = len(robot.links)
    names = kin.names
    # The tool wrench seen in frame N, moment about O_N.
    Te = _child_transform(kin, n_links - 1)
    Re, Pe = rotation(Te), translation(Te)
    f_child = rec("ne.std.inward.tool_force", {"e": tool, "i": names[n_links - 1]},
                  times(Re, robot.tool_force), _mul(Re, robot.tool_force))
    n_child = rec("ne.std.inward.tool_moment", {"e": tool, "i": names[n_links - 1]},
                  plus(times(Re, robot.tool_moment), cross(Pe, times(Re, robot.tool_force))),
                  _mul(Re, robot.tool_moment) + Pe.cross(_mul(Re, robot.tool_force)))
    f_all, n_all, tau = [None] * n_links, [None] * n_links, [None] * n_links
    R = sp.ImmutableMatrix(sp.eye(3))
    for k in reversed(range(n_links)):
        link = robot.links[k]
        i = names[k]
        child = str(k + 2)
        labels = {"i": i, "c": child, "p": "0" if k == 0 else names[k - 1]}
        Ri = rotation(kin.link_T[k])
        pstar = _mul(Ri.T, translation(kin.link_T[k]))
        f = rec("ne.std.inward.force", labels, plus(times(R, f_child), F_all[k]), _mul(R, f_child) + F_all[k])
        n = rec("ne.std.inward.moment", labels,
                plus(times(R, n_child), cross(pstar, times(R, f_child)),
                     cross(plus(pstar, link.com), F_all[k]), N_all[k]),
                _mul(R, n_child) + pstar.cross(_mul(R, f_child)) + (pstar + link.com).cross(F_all[k]) + N_all[k])
        axis = _mul(Ri.T, Z)   # z_{i-1} seen in frame i
        acting = n if link.joint == "revolute" else f
        t = _mul(acting.T, axis)[0]
        rec.steps.append(Step(f"ne.std.inward.tau.{link.joint}", labels,
                              (times(sp.Transpose(acting), times(sp.Transpose(Ri), Z)), t)
                              if rec.detailed else (t,)))
        f_all[k], n_all[k], tau[k] = f, n, t
        f_child, n_child, R = f, n, Ri
    return f_all, n_all, tau
