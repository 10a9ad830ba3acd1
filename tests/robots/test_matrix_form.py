"""M, C (Christoffel), G and the skew-symmetry of Mdot - 2C."""

import sympy as sp

from robodyn.solvers.robots.matrix_form import christoffel_C, factorize
from robodyn.solvers.robots.kinematics import forward_kinematics
from robodyn.solvers.robots.newton_euler import newton_euler
from robodyn.solvers.robots.simplify import matrices_equal, vanishes
from support.textbook_robots import g, l1, lc1, lc2, m1, m2, planar_2r, q1, q2, scara_rrp_standard
from support.unit05_robots import e10_robot, e11_robot

R = lambda n: sp.Symbol(n, real=True)   # noqa: E731


def _factorize(robot):
    return factorize(robot, newton_euler(robot, forward_kinematics(robot), detailed=False).tau)


def test_planar_elbow_coriolis_and_gravity_are_spongs():
    qd1, qd2 = R("theta1_dot"), R("theta2_dot")
    h = -m2 * l1 * lc2 * sp.sin(q2)
    fact = _factorize(planar_2r("modified"))
    assert matrices_equal(fact.C, sp.Matrix([[h * qd2, h * (qd1 + qd2)], [-h * qd1, 0]]))
    G = sp.Matrix([(m1 * lc1 + m2 * l1) * g * sp.cos(q1) + m2 * lc2 * g * sp.cos(q1 + q2),
                   m2 * lc2 * g * sp.cos(q1 + q2)])
    assert matrices_equal(fact.G, G)


def test_christoffel_of_a_constant_inertia_is_zero():
    a, b = sp.symbols("a b", positive=True)
    assert christoffel_C(sp.Matrix([[a, 0], [0, b]]), (q1, q2), (R("x"), R("y"))) == sp.zeros(2)


def test_mdot_minus_2c_is_skew_for_the_seed_robots_and_a_standard_rrp():
    for build in (e10_robot, e11_robot, scara_rrp_standard):
        fact = _factorize(build())
        S = fact.Mdot_minus_2C
        assert fact.skew_symmetric, build.__name__
        assert all(vanishes(S[i, i]) for i in range(S.rows))


def test_a_valid_but_non_christoffel_split_is_not_skew():
    # C' = C + K with K q̇ = 0 still gives tau, but Mdot - 2C' is not skew: the check can fail.
    fact = _factorize(planar_2r("modified"))
    qd1, qd2 = R("theta1_dot"), R("theta2_dot")
    K = sp.Matrix([[qd2, -qd1], [0, 0]])
    S = fact.Mdot - 2 * (fact.C + K)
    assert not all(vanishes(S[i, j] + S[j, i]) for i in range(2) for j in range(2))


def test_matrix_form_reproduces_tau():
    robot = scara_rrp_standard()
    tau = newton_euler(robot, forward_kinematics(robot), detailed=False).tau
    fact = factorize(robot, tau)
    qd, qdd = sp.Matrix(robot.qd), sp.Matrix(robot.qdd)
    assert matrices_equal(tau, fact.M * qdd + fact.C * qd + fact.G)


def test_factorize_makes_only_the_sections_asked_for():
    robot = planar_2r("modified")
    tau = newton_euler(robot, forward_kinematics(robot), detailed=False).tau
    only_matrices = factorize(robot, tau, skew_symmetry=False)
    assert [s.key for s in only_matrices.steps] == ["section.fact", "fact.model", "fact.M",
                                                    "fact.C", "fact.G"]
    assert only_matrices.Mdot is None and only_matrices.skew_symmetric is None
    only_skew = factorize(robot, tau, matrices=False)
    assert [s.key for s in only_skew.steps] == ["section.fact", "fact.Mdot",
                                                "fact.Mdot_minus_2C", "fact.skew.holds"]
    assert only_skew.skew_symmetric is True
    # M, C, G are the same whichever sections are recorded.
    assert only_skew.C == only_matrices.C and only_skew.G == only_matrices.G
    h = -m2 * l1 * lc2 * sp.sin(q2)
    assert vanishes(only_skew.Mdot[0, 1] - h * R("theta2_dot"))
