"""The customized Newton-Euler recursion on its own: τ of a planar 2R arm in closed form."""

import sympy as sp

from robodyn.solvers.exercise.model import Link, Robot
from robodyn.solvers.robots.cse.program import ZERO3, Program
from robodyn.solvers.robots.cse.recursion import Chain, RecursionLink

R = lambda name: sp.Symbol(name, real=True)       # noqa: E731
P = lambda name: sp.Symbol(name, positive=True)   # noqa: E731
q1, q2 = R("q1"), R("q2")
l1, lc1, lc2, m1, m2, g, I1, I2 = (P(n) for n in "l1 lc1 lc2 m1 m2 g I1 I2".split())
Z = sp.Integer(0)


def planar_2r() -> Robot:
    """Spong's elbow arm (modified DH), gravity along -y0, inertias about z only."""
    def inertia(I):
        return sp.ImmutableMatrix(sp.diag(0, 0, I))
    links = (Link("revolute", q1, Z, Z, Z, q1, Z, m1, sp.ImmutableMatrix([lc1, 0, 0]), inertia(I1)),
             Link("revolute", q2, Z, l1, Z, q2, Z, m2, sp.ImmutableMatrix([lc2, 0, 0]), inertia(I2)))
    return Robot("modified", links, sp.ImmutableMatrix([0, -g, 0]))


def closed_form(qd, qdd):
    """Spong's τ = M q̈ + C q̇ + G of the elbow arm."""
    c2, h = sp.cos(q2), -m2 * l1 * lc2 * sp.sin(q2)
    M11 = m1 * lc1 ** 2 + m2 * (l1 ** 2 + lc2 ** 2 + 2 * l1 * lc2 * c2) + I1 + I2
    M12 = m2 * (lc2 ** 2 + l1 * lc2 * c2) + I2
    M22 = m2 * lc2 ** 2 + I2
    G1 = (m1 * lc1 + m2 * l1) * g * sp.cos(q1) + m2 * lc2 * g * sp.cos(q1 + q2)
    G2 = m2 * lc2 * g * sp.cos(q1 + q2)
    return (M11 * qdd[0] + M12 * qdd[1] + h * qd[1] * qd[0] + h * (qd[0] + qd[1]) * qd[1] + G1,
            M12 * qdd[0] + M22 * qdd[1] - h * qd[0] ** 2 + G2)


def _expanded(program: Program, exprs):
    return [program.block(sp.Matrix([e])).expanded()[0] for e in exprs]


def _same(a, b) -> bool:
    return sp.simplify(sp.expand_trig(sp.expand(a - b))) == 0


def test_the_recursion_gives_the_closed_form_tau_of_a_planar_2r_arm():
    robot = planar_2r()
    chain = Chain(robot, Program("x"))
    qd, qdd = (R("qd1"), R("qd2")), (R("qdd1"), R("qdd2"))
    tau = chain.rne(qd, None, qdd, (0, g, 0), False)
    expected = closed_form(qd, qdd)
    for got, want in zip(_expanded(chain.program, tau), expected):
        assert _same(got, want)


def test_the_chain_holds_joint_frame_links_with_grouped_parallel_axes():
    chain = Chain(planar_2r(), Program("x"))
    assert len(chain.links) == 2 and all(isinstance(l, RecursionLink) for l in chain.links)
    assert all(l.revolute for l in chain.links)
    # Joint 2 is parallel to joint 1 (zero twist): its rotation is grouped as RotZ(q1 + q2).
    assert chain.links[0].grouped is None and chain.links[1].grouped is not None
    grouped = sp.Matrix(chain.links[1].grouped)
    values = dict(chain.program.assignments)
    grouped = grouped.xreplace(values).xreplace(values)
    assert _same(grouped[0, 0], sp.cos(q1 + q2)) and _same(grouped[1, 0], sp.sin(q1 + q2))


def test_polarised_recursion_with_a_unit_velocity_is_the_christoffel_column():
    # C(q, q̇) e_j = B(q̇, e_j): with q̇ = e_1 and qb = e_2 the velocity torques are the
    # symmetric bilinear form, here ½ h for both rows' cross term of Spong's C.
    chain = Chain(planar_2r(), Program("x"))
    zeros = [Z, Z]
    h = -m2 * l1 * lc2 * sp.sin(q2)
    tau = chain.rne([sp.S.One, Z], [Z, sp.S.One], zeros, ZERO3, False)
    c1, c2 = _expanded(chain.program, tau)
    # V(a) = h a2 a1 + h (a1 + a2) a2 (row 1), -h a1² (row 2): B(e1, e2) = h, 0.
    assert _same(c1, h) and _same(c2, 0)
    # No velocity, no acceleration, no gravity: nothing moves the arm.
    assert _expanded(chain.program, chain.rne(zeros, None, zeros, ZERO3, False)) == [0, 0]
