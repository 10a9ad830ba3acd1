"""Timings of the robot solver (a table on stdout; not a test).

Rows:
- seed exercise 11 (RRRR, all symbolic): the whole solution -- kinematics, Jacobians,
  energies, readable tau, M, C, G, skew-symmetry and every step;
- seed exercise 10 (PRR, all symbolic), Newton-Euler, same scope;
- Puma 560 with numeric geometry (symbolic in q, q̇, q̈): tau, M, C, G;
- the generic RRR arm with a tool (exercises/robots/rrr-generic-tool.yaml: every length,
  offset, centre of mass and inertia product symbolic, a 30° twist), readable form, side by
  side with the same solve through sympy's own ``expand``, ``factor`` and ``factor_terms``
  and the quiet cross-check's other method computed by sympy (the readable path before its
  sparse-polynomial algebra and exact ring cross-check): the solutions are identical, only
  the time differs;
- peer: sympy.physics.mechanics (Kane's method) on the planar elbow arm, for scale.

Puma 560 data: Peter Corke's Robotics Toolbox for Python, ``roboticstoolbox/models/DH/
Puma560.py`` (standard DH, SI units, "Armstrong, Khatib, Burdick 1986" kinematics with
Corke's 1996 dynamic parameters). Decimals are taken as exact rationals.

Run: ``.venv/bin/python bench/bench_robots.py``
"""

from __future__ import annotations

import sys
import time
from contextlib import contextmanager
from pathlib import Path

import sympy as sp

from robodyn.solvers.exercise.model import Exercise, Link, Robot, RobotProblem, Text
from robodyn.solvers.robots.solver import solve_robot

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))


def puma560() -> Robot:
    r = sp.Rational
    a = [0, r("0.4318"), r("0.0203"), 0, 0, 0]
    d = [0, 0, r("0.15005"), r("0.4318"), 0, 0]
    alpha = [sp.pi / 2, 0, -sp.pi / 2, sp.pi / 2, -sp.pi / 2, 0]
    mass = [0, r("17.4"), r("4.8"), r("0.82"), r("0.34"), r("0.09")]
    com = [[0, 0, 0], [r("-0.3638"), r("0.006"), r("0.2275")], [r("-0.0203"), r("-0.0141"), r("0.070")],
           [0, r("0.019"), 0], [0, 0, 0], [0, 0, r("0.032")]]
    inertia = [[0, r("0.35"), 0], [r("0.13"), r("0.524"), r("0.539")], [r("0.066"), r("0.086"), r("0.0125")],
               [r("1.8e-3"), r("1.3e-3"), r("1.8e-3")], [r("0.3e-3"), r("0.4e-3"), r("0.3e-3")],
               [r("0.15e-3"), r("0.15e-3"), r("0.04e-3")]]
    links = []
    for i in range(6):
        q = sp.Symbol(f"q{i + 1}", real=True)
        links.append(Link("revolute", q, alpha[i], a[i], d[i], q, sp.S.Zero, sp.S(mass[i]),
                          sp.ImmutableMatrix(com[i]), sp.ImmutableMatrix(sp.diag(*inertia[i]))))
    return Robot("standard", tuple(links), sp.ImmutableMatrix([0, 0, -r("9.81")]))


def _exercise(robot, method, want):
    return Exercise("bench", None, Text("bench"), Text(""), "robot", RobotProblem(robot, method, tuple(want)))


def _timed(label, fn):
    start, cpu = time.perf_counter(), time.process_time()
    detail = fn()
    return label, time.perf_counter() - start, time.process_time() - cpu, detail


def _mechanics_planar_elbow():
    """Kane's method in sympy.physics.mechanics on the planar 2R (mass matrix + forcing)."""
    from sympy.physics import mechanics as me
    q1, q2 = me.dynamicsymbols("q1 q2")
    u1, u2 = me.dynamicsymbols("u1 u2")
    l1, lc1, lc2, m1, m2, g, I1, I2 = sp.symbols("l1 lc1 lc2 m1 m2 g I1 I2", positive=True)
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (q1, N.z))
    B = A.orientnew("B", "Axis", (q2, A.z))
    A.set_ang_vel(N, u1 * N.z)
    B.set_ang_vel(A, u2 * A.z)
    O = me.Point("O")
    O.set_vel(N, 0)
    C1 = O.locatenew("C1", lc1 * A.x)
    J = O.locatenew("J", l1 * A.x)
    C2 = J.locatenew("C2", lc2 * B.x)
    C1.v2pt_theory(O, N, A)
    J.v2pt_theory(O, N, A)
    C2.v2pt_theory(J, N, B)
    bodies = [me.RigidBody("a", C1, A, m1, (me.inertia(A, 0, 0, I1), C1)),
              me.RigidBody("b", C2, B, m2, (me.inertia(B, 0, 0, I2), C2))]
    loads = [(C1, -m1 * g * N.y), (C2, -m2 * g * N.y)]
    kane = me.KanesMethod(N, q_ind=[q1, q2], u_ind=[u1, u2],
                          kd_eqs=[q1.diff() - u1, q2.diff() - u2])
    kane.kanes_equations(bodies, loads)
    return sp.simplify(kane.mass_matrix), sp.simplify(kane.forcing)


@contextmanager
def _sympy_simplification():
    """The readable path as it was before its fast algebra: sympy's own expand, factor and
    factor_terms (caches cleared), and the quiet cross-check by the other method in sympy,
    compared with sympy's expand_trig (instead of the exact ring derivation)."""
    from robodyn.solvers.expressions.trig import vanishes
    from robodyn.solvers.robots import euler_lagrange, matrix_form, simplify, solver
    from robodyn.solvers.robots.cross_check import Unreadable

    def through_sympy(*args):
        raise Unreadable

    def unread(*args):
        return None

    patches = [(simplify, "expand_polynomial", sp.expand), (simplify, "expand_collected", unread),
               (simplify, "_factor_terms", sp.factor_terms), (simplify, "factorization", unread),
               (matrix_form, "expand_collected", unread), (matrix_form, "expanded_derivative", sp.diff),
               (euler_lagrange, "derivative", sp.diff), (solver, "methods_agree", through_sympy),
               (solver, "identically_zero", vanishes), (matrix_form, "identically_zero", vanishes)]
    saved = [(module, name, getattr(module, name)) for module, name, _ in patches]
    for module, name, value in patches:
        setattr(module, name, value)
    for cached in (simplify._simplify_cached, simplify._factor_inner):
        cached.cache_clear()
    try:
        yield
    finally:
        for module, name, value in saved:
            setattr(module, name, value)
        for cached in (simplify._simplify_cached, simplify._factor_inner):
            cached.cache_clear()


def _generic_arm(sympy_only: bool) -> int:
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.robots import simplify
    for cached in (simplify._simplify_cached, simplify._factor_inner, simplify._factor_terms):
        cached.cache_clear()
    exercise = load_exercise(ROOT / "exercises" / "robots" / "rrr-generic-tool.yaml")
    if sympy_only:
        with _sympy_simplification():
            return len(solve_robot(exercise, "readable").steps)
    return len(solve_robot(exercise, "readable").steps)


def main() -> None:
    from support.textbook_robots import planar_2r
    from support.unit05_robots import e10_robot, e11_robot
    all_wants = ("kinematics", "jacobians", "energies", "dynamics", "matrices", "skew_symmetry")
    rows = [
        _timed("seed e11 RRRR, symbolic, EL: everything + steps",
               lambda: len(solve_robot(_exercise(e11_robot(), "euler-lagrange", all_wants)).steps)),
        _timed("seed e10 PRR, symbolic, NE: everything + steps",
               lambda: len(solve_robot(_exercise(e10_robot(), "newton-euler", all_wants)).steps)),
        _timed("planar 2R, symbolic, both methods",
               lambda: len(solve_robot(_exercise(planar_2r("modified"), "both", all_wants)).steps)),
        _timed("Puma 560, numeric geometry, NE: tau, M, C, G (readable form)",
               lambda: len(solve_robot(_exercise(puma560(), "newton-euler",
                                                 ("dynamics", "matrices")), "readable").steps)),
        _timed("Puma 560, numeric geometry: tau, M, C, G (CSE form, the default)",
               lambda: len(solve_robot(_exercise(puma560(), "newton-euler",
                                                 ("dynamics", "matrices")), "cse").steps)),
        _timed("generic RRR arm + tool, symbolic, readable form (NE, quiet EL cross-check)",
               lambda: _generic_arm(False)),
        _timed("  the same through sympy's expand/factor/factor_terms, sympy cross-check",
               lambda: _generic_arm(True)),
        _timed("peer: sympy.physics.mechanics Kane, planar 2R (M, forcing)",
               lambda: (_mechanics_planar_elbow(), "M, forcing")[1]),
    ]
    width = max(len(r[0]) for r in rows)
    # CPU seconds are the figure to read on a shared machine; wall seconds include waiting.
    print(f"{'case':<{width}}  {'wall s':>8}  {'CPU s':>8}  detail")
    for label, seconds, cpu, detail in rows:
        print(f"{label:<{width}}  {seconds:8.2f}  {cpu:8.2f}  {detail} "
              f"{'steps' if isinstance(detail, int) else ''}")


if __name__ == "__main__":
    main()
