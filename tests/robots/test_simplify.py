"""Readable forms and exact zero tests of trig polynomials."""

import sympy as sp

from robodyn.solvers.robots.simplify import readable, readable_matrix, simplify_trig

c, s = sp.cos, sp.sin


def test_simplify_trig_writes_angle_sums_and_removes_pythagoras():
    L, m = sp.symbols("L m", positive=True)
    t2, t3 = sp.symbols("theta2 theta3", real=True)
    assert simplify_trig(L * c(t2) * c(t3) - L * s(t2) * s(t3)) == L * c(t2 + t3)
    assert simplify_trig(m * L ** 2 * s(t2) ** 2 + m * L ** 2 * c(t2) ** 2) == m * L ** 2
    assert simplify_trig(s(t2) * c(t3) + c(t2) * s(t3)) == s(t2 + t3)


def test_readable_collects_by_accelerations_and_velocity_products():
    m, L = sp.symbols("m L", positive=True)
    t2, t2d, t2dd = sp.symbols("theta2 theta2_dot theta2_ddot", real=True)
    expr = m * L ** 2 * t2dd * (s(t2) ** 2 + c(t2) ** 2) + m * L * t2d ** 2 * c(t2) * 2 - m * L * t2d ** 2 * c(t2)
    assert readable(expr, (t2d,), (t2dd,), (m,)) == m * L ** 2 * t2dd + m * L * c(t2) * t2d ** 2
    assert readable_matrix(sp.Matrix([expr, 0]), (t2d,), (t2dd,), (m,)) == \
        sp.ImmutableMatrix([m * L ** 2 * t2dd + m * L * c(t2) * t2d ** 2, 0])
