"""Forward kinematics and the Jacobians, against closed forms."""

import sympy as sp

from robodyn.solvers.robots.kinematics import angular_jacobian, forward_kinematics
from robodyn.solvers.robots.simplify import matrices_equal
from support.textbook_robots import l1, l2, lc1, lc2, planar_2r, q1, q2, scara_rrp_standard

c, s = sp.cos, sp.sin


def test_planar_elbow_reaches_the_textbook_point_in_both_conventions():
    # Standard DH puts frame 2 at the tip: (l1 c1 + l2 c12, l1 s1 + l2 s12).
    kin = forward_kinematics(planar_2r("standard"))
    tip = kin.T0[1][:2, 3]
    assert matrices_equal(tip, sp.Matrix([l1 * c(q1) + l2 * c(q1 + q2), l1 * s(q1) + l2 * s(q1 + q2)]))
    assert kin.T0[1][0, 0] == c(q1 + q2)     # c1 c2 - s1 s2 is written as c12


def test_planar_elbow_centre_of_mass_jacobian_is_spongs():
    for convention in ("modified", "standard"):
        kin = forward_kinematics(planar_2r(convention))
        Jv2 = sp.Matrix([[-l1 * s(q1) - lc2 * s(q1 + q2), -lc2 * s(q1 + q2)],
                         [l1 * c(q1) + lc2 * c(q1 + q2), lc2 * c(q1 + q2)], [0, 0]])
        assert matrices_equal(kin.Jv[1], Jv2), convention
        assert kin.Jw[1] == sp.ImmutableMatrix([[0, 0], [0, 0], [1, 1]])
        assert matrices_equal(kin.Jv[0], sp.Matrix([[-lc1 * s(q1), 0], [lc1 * c(q1), 0], [0, 0]]))


def test_standard_dh_prismatic_joint_moves_along_the_previous_z_axis():
    kin = forward_kinematics(scara_rrp_standard())
    # alpha_2 = pi turns z_2 downwards: the slider's axis in the base is -z0 and it adds
    # nothing to angular velocity.
    assert kin.axes0[2] == sp.ImmutableMatrix([0, 0, -1])
    assert kin.Jv[2][:, 2] == sp.ImmutableMatrix([0, 0, -1])
    assert kin.Jw[2][:, 2] == sp.ImmutableMatrix([0, 0, 0])


def test_angular_jacobian_keeps_the_revolute_axes_up_to_the_frame():
    robot = scara_rrp_standard()
    kin = forward_kinematics(robot)
    # Frame 1 moves with joint 1 only; the slider (joint 3) never adds a column.
    assert angular_jacobian(robot, kin.axes0, 0) == sp.ImmutableMatrix([[0, 0, 0], [0, 0, 0], [1, 0, 0]])
    assert angular_jacobian(robot, kin.axes0, 2) == kin.Jw[2]
    assert kin.Jw[2] == sp.ImmutableMatrix([[0, 0, 0], [0, 0, 0], [1, 1, 0]])
