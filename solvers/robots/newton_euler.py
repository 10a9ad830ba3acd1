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
environment, tool frame) starts the inward pass.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import sympy as sp

from robodyn.solvers.unevaluated import cross, plus, times
from robodyn.solvers.robots.kinematics import Kinematics, grouping_symbols, rotation, translation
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
    q, qd, qdd = robot.q, robot.qd, robot.qdd

    def tidy(v):
        if not detailed:
            # Expanding each term (and merging angle sums) keeps big robots' terms from
            # swelling into nested products; readable forms wait until tau.
            return sp.ImmutableMatrix(v.rows, v.cols, [combine_trig(e) for e in v])
        return sp.ImmutableMatrix(v.rows, v.cols, [readable(e, q, qd, qdd, grouping) for e in v])

    rec = _Recorder(tidy, detailed)
    n_links = len(robot.links)
    names = kin.names
    tool = "e" if robot.tool is not None else str(n_links + 1)
    rec.steps.append(section("ne.outward"))
    w, wd, vd = ZERO, ZERO, _vec(-robot.gravity)
    for key, value in (("omega", w), ("omegadot", wd), ("vdot", vd),
                       ("force", robot.tool_force), ("moment", robot.tool_moment)):
        rec.steps.append(Step(f"ne.initial.{key}", {"e": tool}, (value,)))
    omega, omega_dot, v_dot, vc_dot, F_all, N_all = [], [], [], [], [], []
    standard = robot.convention == "standard"
    prefix = "ne.std" if standard else "ne"
    for k, link in enumerate(robot.links):
        i, p = names[k], ("0" if k == 0 else names[k - 1])
        labels = {"i": i, "p": p}
        R = rotation(kin.link_T[k])
        Rt = R.T
        P = translation(kin.link_T[k])
        q_d, q_dd = link.qd, link.qdd
        kind = link.joint
        if not standard:
            if kind == "revolute":
                w_new = rec(f"ne.outward.omega.{kind}", labels,
                            plus(times(sp.Transpose(R), w), times(q_d, Z)), Rt * w + q_d * Z)
                wd_new = rec(f"ne.outward.omegadot.{kind}", labels,
                             plus(times(sp.Transpose(R), wd), cross(times(sp.Transpose(R), w), times(q_d, Z)),
                                  times(q_dd, Z)),
                             Rt * wd + (Rt * w).cross(q_d * Z) + q_dd * Z)
                vd_new = rec(f"ne.outward.vdot.{kind}", labels,
                             times(sp.Transpose(R), plus(cross(wd, P), cross(w, cross(w, P)), vd)),
                             Rt * (wd.cross(P) + w.cross(w.cross(P)) + vd))
            else:
                w_new = rec(f"ne.outward.omega.{kind}", labels, times(sp.Transpose(R), w), Rt * w)
                wd_new = rec(f"ne.outward.omegadot.{kind}", labels, times(sp.Transpose(R), wd), Rt * wd)
                vd_new = rec(f"ne.outward.vdot.{kind}", labels,
                             plus(times(sp.Transpose(R), plus(vd, cross(wd, P), cross(w, cross(w, P)))),
                                  times(2, cross(w_new, times(q_d, Z))), times(q_dd, Z)),
                             Rt * (vd + wd.cross(P) + w.cross(w.cross(P)))
                             + 2 * w_new.cross(q_d * Z) + q_dd * Z)
        else:
            pstar = _vec(Rt * P)
            if kind == "revolute":
                w_new = rec(f"ne.std.outward.omega.{kind}", labels,
                            times(sp.Transpose(R), plus(w, times(q_d, Z))), Rt * (w + q_d * Z))
                wd_new = rec(f"ne.std.outward.omegadot.{kind}", labels,
                             times(sp.Transpose(R), plus(wd, cross(w, times(q_d, Z)), times(q_dd, Z))),
                             Rt * (wd + w.cross(q_d * Z) + q_dd * Z))
                vd_new = rec(f"ne.std.outward.vdot.{kind}", labels,
                             plus(cross(wd_new, pstar), cross(w_new, cross(w_new, pstar)),
                                  times(sp.Transpose(R), vd)),
                             wd_new.cross(pstar) + w_new.cross(w_new.cross(pstar)) + Rt * vd)
            else:
                w_new = rec(f"ne.std.outward.omega.{kind}", labels, times(sp.Transpose(R), w), Rt * w)
                wd_new = rec(f"ne.std.outward.omegadot.{kind}", labels, times(sp.Transpose(R), wd), Rt * wd)
                vd_new = rec(f"ne.std.outward.vdot.{kind}", labels,
                             plus(times(sp.Transpose(R), plus(vd, times(q_dd, Z))), cross(wd_new, pstar),
                                  times(2, cross(w_new, times(sp.Transpose(R), times(q_d, Z)))),
                                  cross(w_new, cross(w_new, pstar))),
                             Rt * (vd + q_dd * Z) + wd_new.cross(pstar)
                             + 2 * w_new.cross(Rt * (q_d * Z)) + w_new.cross(w_new.cross(pstar)))
        c = link.com
        vc = rec(f"{prefix}.outward.vcdot", labels,
                 plus(cross(wd_new, c), cross(w_new, cross(w_new, c)), vd_new),
                 wd_new.cross(c) + w_new.cross(w_new.cross(c)) + vd_new)
        I = link.inertia
        F = rec(f"{prefix}.outward.force", labels, times(link.mass, vc), link.mass * vc)
        N = rec(f"{prefix}.outward.moment", labels,
                plus(times(I, wd_new), cross(w_new, times(I, w_new))),
                I * wd_new + w_new.cross(I * w_new))
        w, wd, vd = w_new, wd_new, vd_new
        omega.append(w), omega_dot.append(wd), v_dot.append(vd), vc_dot.append(vc)
        F_all.append(F), N_all.append(N)

    rec.steps.append(section("ne.inward"))
    inward = _inward_standard if standard else _inward_modified
    f_all, n_all, tau = inward(robot, kin, rec, F_all, N_all, tool)
    tau_vec = sp.ImmutableMatrix([readable(t, q, qd, qdd, grouping) for t in tau])
    rec.steps.append(Step("ne.result", {}, (tau_vec,)))
    return NewtonEuler(tau_vec, tuple(omega), tuple(omega_dot), tuple(v_dot), tuple(vc_dot),
                       tuple(F_all), tuple(N_all), tuple(f_all), tuple(n_all), tuple(rec.steps))


def _child_transform(robot: Robot, kin: Kinematics, k: int) -> sp.ImmutableMatrix:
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
        Tc = _child_transform(robot, kin, k)
        R, P = rotation(Tc), translation(Tc)
        f = rec("ne.inward.force", labels, plus(times(R, f_child), F_all[k]), R * f_child + F_all[k])
        needs_moment = link.joint == "revolute" or k > 0
        if needs_moment:
            n = rec("ne.inward.moment", labels,
                    plus(N_all[k], times(R, n_child), cross(link.com, F_all[k]), cross(P, times(R, f_child))),
                    N_all[k] + R * n_child + link.com.cross(F_all[k]) + P.cross(R * f_child))
        else:
            n = None
            rec.steps.append(Step("ne.inward.moment_not_needed", labels))
        if link.joint == "revolute":
            t = (n.T * Z)[0]
            rec.steps.append(Step("ne.inward.tau.revolute", labels,
                                  (times(sp.Transpose(n), Z), t) if rec.detailed else (t,)))
        else:
            t = (f.T * Z)[0]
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
    Te = _child_transform(robot, kin, n_links - 1)
    Re, Pe = rotation(Te), translation(Te)
    f_child = rec("ne.std.inward.tool_force", {"e": tool, "i": names[n_links - 1]},
                  times(Re, robot.tool_force), Re * robot.tool_force)
    n_child = rec("ne.std.inward.tool_moment", {"e": tool, "i": names[n_links - 1]},
                  plus(times(Re, robot.tool_moment), cross(Pe, times(Re, robot.tool_force))),
                  Re * robot.tool_moment + Pe.cross(Re * robot.tool_force))
    f_all, n_all, tau = [None] * n_links, [None] * n_links, [None] * n_links
    R = sp.ImmutableMatrix(sp.eye(3))
    for k in reversed(range(n_links)):
        link = robot.links[k]
        i = names[k]
        child = str(k + 2)
        labels = {"i": i, "c": child, "p": "0" if k == 0 else names[k - 1]}
        Ri = rotation(kin.link_T[k])
        pstar = _vec(Ri.T * translation(kin.link_T[k]))
        f = rec("ne.std.inward.force", labels, plus(times(R, f_child), F_all[k]), R * f_child + F_all[k])
        n = rec("ne.std.inward.moment", labels,
                plus(times(R, n_child), cross(pstar, times(R, f_child)),
                     cross(plus(pstar, link.com), F_all[k]), N_all[k]),
                R * n_child + pstar.cross(R * f_child) + (pstar + link.com).cross(F_all[k]) + N_all[k])
        axis = _vec(Ri.T * Z)   # z_{i-1} seen in frame i
        acting = n if link.joint == "revolute" else f
        t = (acting.T * axis)[0]
        rec.steps.append(Step(f"ne.std.inward.tau.{link.joint}", labels,
                              (times(sp.Transpose(acting), times(sp.Transpose(Ri), Z)), t)
                              if rec.detailed else (t,)))
        f_all[k], n_all[k], tau[k] = f, n, t
        f_child, n_child, R = f, n, Ri
    return f_all, n_all, tau
