"""Euler-Lagrange: energies and the inertia matrix against closed forms and the seed."""

import sympy as sp

from robodyn.solvers.robots.euler_lagrange import euler_lagrange
from robodyn.solvers.robots.kinematics import forward_kinematics
from robodyn.solvers.robots.simplify import matrices_equal, vanishes
from support.textbook_robots import I1, I2, g, l1, lc1, lc2, m1, m2, planar_2r, q1, q2
from support.unit05_robots import e11_robot

c, s = sp.cos, sp.sin


def _el(robot):
    return euler_lagrange(robot, forward_kinematics(robot))


def test_planar_elbow_inertia_matrix_is_spongs():
    M11 = m1 * lc1 ** 2 + m2 * (l1 ** 2 + lc2 ** 2 + 2 * l1 * lc2 * c(q2)) + I1 + I2
    M12 = m2 * (lc2 ** 2 + l1 * lc2 * c(q2)) + I2
    M22 = m2 * lc2 ** 2 + I2
    for convention in ("modified", "standard"):
        assert matrices_equal(_el(planar_2r(convention)).M, sp.Matrix([[M11, M12], [M12, M22]])), convention


def test_planar_elbow_potential_energy_is_height_times_weight():
    U = m1 * g * lc1 * s(q1) + m2 * g * (l1 * s(q1) + lc2 * s(q1 + q2))
    assert vanishes(_el(planar_2r("modified")).potential_energy - U)


def test_kinetic_energy_is_half_qdot_M_qdot_and_lagrangian_is_T_minus_U():
    el = _el(planar_2r("standard"))
    qd = sp.Matrix(planar_2r("standard").qd)
    assert vanishes(el.kinetic_energy - (qd.T * el.M * qd)[0] / 2)
    assert vanishes(el.lagrangian - (el.kinetic_energy - el.potential_energy))


def test_e11_energy_terms_of_link_2_match_the_source():
    el = _el(e11_robot())
    steps = {(st.key, st.labels.get("i")): st.result for st in el.steps}
    L2, l2 = sp.Symbol("L2", positive=True), sp.Symbol("l2", positive=True)
    m2_, Ixx2, Iyy2, Izz2 = (sp.Symbol(n, positive=True) for n in ("m2", "Ixx2", "Iyy2", "Izz2"))
    t2 = sp.Symbol("theta2", real=True)
    # The source prints m2 twice (m2 (m2 (...))); the product has it once.
    trans = sp.zeros(4)
    trans[0, 0], trans[1, 1] = m2_ * (2 * l2 * L2 * c(t2) + L2 ** 2 + l2 ** 2 * c(t2) ** 2), m2_ * l2 ** 2
    rot = sp.zeros(4)
    rot[0, 0], rot[1, 1] = s(t2) ** 2 * Ixx2 + c(t2) ** 2 * Iyy2, Izz2
    assert matrices_equal(steps[("el.kinetic.translational", "2")], trans)
    assert matrices_equal(steps[("el.kinetic.rotational", "2")], rot)
    m1_ = sp.Symbol("m1", positive=True)
    first = sp.zeros(4)
    first[0, 0] = m1_ * L2 ** 2
    assert steps[("el.kinetic.translational", "1")] == sp.ImmutableMatrix(first)
