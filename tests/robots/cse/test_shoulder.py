"""The shoulder's projected moments, the wrist's Euler form and the force/acceleration units:
each rule on a small case that can be checked by hand or against the plain formula."""

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.exercise.model import Link, Robot
from robodyn.solvers.robots.cse.model import fast_tau
from robodyn.solvers.robots.cse.program import Program, cross, matTvec, matvec
from robodyn.solvers.robots.cse.recursion import Chain, RecursionLink, _gyroscopic
from robodyn.solvers.robots.cse.shoulder import dot, projected_moment, shoulder_end, \
    shoulder_levers
from robodyn.solvers.robots.symbols import substituted_robot

EXERCISES = Path(__file__).resolve().parents[3] / "exercises"
rng = np.random.default_rng(5)


def numbers(n):
    return [sp.Rational(int(v * 1000), 1000) for v in rng.uniform(-1, 1, n)]


def expanded(program: Program, expr):
    return program.block(sp.Matrix([expr])).expanded()[0]


def rot_z(t):
    c, s = sp.cos(t), sp.sin(t)
    return ((c, -s, 0), (s, c, 0), (0, 0, 1))


@pytest.mark.parametrize("name, end", [("puma560", 2), ("panda", 1), ("stanford", 1)])
def test_the_shoulder_is_link_1_and_the_zero_twist_revolute_links_after_it(name, end):
    problem = load_exercise(EXERCISES / "robots" / f"{name}.yaml").problem
    chain = Chain(substituted_robot(problem.robot, problem.values), Program("x"))
    assert shoulder_end(chain.links) == end


def test_no_shoulder_when_the_first_joint_slides():
    body = RecursionLink(False, rot_z(0), (0, 0, 0), 1, (0, 0, 0), ((0,) * 3,) * 3)
    assert shoulder_end([body, body]) == -1


def test_projected_moment_is_the_moment_along_z_and_along_the_first_axis():
    # ω = q̇0 a + r z with a general a (a_z ≠ 0): z·N and a·N from the one product b·Jω
    # must equal the projections of the full N = J ω̇ + ω × Jω + MS × v̇.
    q0, r = sp.symbols("q0 r", real=True)
    a = tuple(numbers(3))
    jxx, jxy, jxz, jyz, jzz = numbers(5)
    J = ((jxx, jxy, jxz), (jxy, 0, jyz), (jxz, jyz, jzz))
    MS = (*numbers(2), 0)
    body = RecursionLink(True, rot_z(0), (0, 0, 0), 0, MS, J)
    w = tuple(q0 * ai for ai in a[:2]) + (q0 * a[2] + r,)
    dw, dv = sp.symbols("dw0:3", real=True), sp.symbols("dv0:3", real=True)
    program = Program("t")
    along_z, along_a = projected_moment(program.name, body, w, dw, dv, a, r, q0)
    N = [sum(J[i][j] * dw[j] for j in range(3)) + g + m
         for i, (g, m) in enumerate(zip(cross(w, matvec(J, w)), cross(MS, dv)))]
    assert sp.expand(expanded(program, along_z) - N[2]) == 0
    assert sp.expand(expanded(program, along_a) - dot(a, N)) == 0


def test_an_axial_shoulder_link_has_its_moment_along_the_first_axis_from_the_spin_alone():
    q0, r, dwz = sp.symbols("q0 r dwz", real=True)
    a = (sp.Rational(3, 5), 0, sp.Rational(4, 5))
    zz = sp.Rational(7, 10)
    body = RecursionLink(True, rot_z(0), (0, 0, 0), 0, (0, 0, 0), ((0, 0, 0), (0, 0, 0), (0, 0, zz)))
    w = (q0 * a[0], 0, q0 * a[2] + r)
    program = Program("t")
    along_z, along_a = projected_moment(program.name, body, w, (0, 0, dwz), (0, 0, 0), a, r, q0)
    # N = J_zz (ω̇_z z + ω_z ω × z): a · (ω × z) = 0, so a · N = a_z J_zz ω̇_z.
    spin = (w[2] * w[1], -w[2] * w[0], 0)   # ω_z (ω × z)
    N = [zz * (e + (dwz if i == 2 else 0)) for i, e in enumerate(spin)]
    assert sp.expand(expanded(program, along_z) - N[2]) == 0
    assert sp.expand(expanded(program, along_a) - dot(a, N)) == 0
    assert sp.expand(expanded(program, along_a) - a[2] * zz * dwz) == 0


def test_the_shoulder_levers_need_no_rotated_force():
    theta = sp.Symbol("theta", real=True)
    R = rot_z(theta)
    p = tuple(numbers(3))
    f = sp.symbols("f0:3", real=True)
    a = (sp.Rational(3, 5), sp.Rational(-4, 5), 0)
    child = matTvec(R, a)
    lever = cross(p, matvec(R, f))
    along_z, along_a = shoulder_levers(p, R, f, a, child)
    assert sp.simplify(along_z - lever[2]) == 0
    assert sp.simplify(sp.expand_trig(along_a - dot(a, lever))) == 0


def test_a_diagonal_inertia_takes_eulers_form_also_polarised():
    program = Program("t")
    wa, wb = sp.symbols("a0:3", real=True), sp.symbols("b0:3", real=True)
    J = ((2, 0, 0), (0, 0, 0), (0, 0, 5))
    got = _gyroscopic(program.name, J, wa, wa, True)
    want = cross(wa, matvec(J, wa))
    assert all(sp.expand(expanded(program, g) - w) == 0 for g, w in zip(got, want))
    got = _gyroscopic(program.name, J, wa, wb, False)
    want = [(x + y) / 2 for x, y in zip(cross(wa, matvec(J, wb)), cross(wb, matvec(J, wa)))]
    assert all(sp.expand(expanded(program, g) - w) == 0 for g, w in zip(got, want))


def test_a_numeric_planar_arm_in_force_and_acceleration_units_keeps_spongs_tau():
    # Spong's elbow arm with numbers: κ is the last link's m lc, λ = g, the links parallel
    # (a shoulder with a_1 = z). τ must be the closed form at any state.
    q1, q2 = sp.symbols("q1 q2", real=True)
    l1, lc1, lc2, m1, m2, g, I1, I2 = (sp.Rational(v) for v in
                                       ("1", "1/2", "2/5", "3", "2", "981/100", "1/10", "1/20"))
    inertia = lambda I: sp.ImmutableMatrix(sp.diag(0, 0, I))   # noqa: E731
    zero = sp.Integer(0)
    links = (Link("revolute", q1, zero, zero, zero, q1, zero, m1, sp.ImmutableMatrix([lc1, 0, 0]),
                  inertia(I1)),
             Link("revolute", q2, zero, l1, zero, q2, zero, m2, sp.ImmutableMatrix([lc2, 0, 0]),
                  inertia(I2)))
    robot = Robot("modified", links, sp.ImmutableMatrix([0, -g, 0]))
    chain = Chain(robot, Program("x"))
    assert chain.force_unit == m2 * lc2 and shoulder_end(chain.links) == 1
    block = fast_tau(robot)
    c2, h = sp.cos(q2), -m2 * l1 * lc2 * sp.sin(q2)
    M11 = m1 * lc1 ** 2 + m2 * (l1 ** 2 + lc2 ** 2 + 2 * l1 * lc2 * c2) + I1 + I2
    M12, M22 = m2 * (lc2 ** 2 + l1 * lc2 * c2) + I2, m2 * lc2 ** 2 + I2
    G1 = (m1 * lc1 + m2 * l1) * g * sp.cos(q1) + m2 * lc2 * g * sp.cos(q1 + q2)
    G2 = m2 * lc2 * g * sp.cos(q1 + q2)
    qd, qdd = robot.qd, robot.qdd
    want = (M11 * qdd[0] + M12 * qdd[1] + h * qd[1] * qd[0] + h * (qd[0] + qd[1]) * qd[1] + G1,
            M12 * qdd[0] + M22 * qdd[1] - h * qd[0] ** 2 + G2)
    for state in rng.uniform(-2, 2, size=(3, 6)):
        env = dict(zip((q1, q2, *qd, *qdd), (sp.Float(v, 30) for v in state)))
        got = block.expanded().xreplace(env)
        for g_, w_ in zip(got, want):
            assert abs(float(g_) - float(w_.xreplace(env))) < 1e-12
