"""Recursive Newton-Euler: closed forms, both DH conventions, prismatic joints, tool wrench,
and agreement with Euler-Lagrange (symbolically, exactly)."""

import sympy as sp

from robodyn.solvers.robots.kinematics import forward_kinematics
from robodyn.solvers.exercise.model import Link, Robot
from robodyn.solvers.robots.newton_euler import newton_euler
from robodyn.solvers.robots.simplify import vanishes

from support.textbook_robots import (I1, I2, P, R, V, Z, _inertia, g, l1, lc1, lc2, m1, m2, m3,
                                     planar_2r, pointer, q1, q2, scara_rrp_standard, tau_el, tau_ne)
from support.unit05_robots import e10_robot

def test_vertical_slider_carries_its_weight():
    # One prismatic joint along z0 with gravity -g z0: tau = m (d_ddot + g).
    d = R("d1")
    robot = Robot("modified", (Link("prismatic", d, Z, Z, d, Z, Z, m1, V([0, 0, P("r")]), _inertia(1)),),
                  V([0, 0, -g]))
    assert sp.expand(tau_ne(robot)[0] - m1 * (R("d1_ddot") + g)) == 0


def test_planar_elbow_matches_spong_in_both_conventions():
    qd1, qd2, qdd1, qdd2 = R("theta1_dot"), R("theta2_dot"), R("theta1_ddot"), R("theta2_ddot")
    c2 = sp.cos(q2)
    M11 = m1 * lc1 ** 2 + m2 * (l1 ** 2 + lc2 ** 2 + 2 * l1 * lc2 * c2) + I1 + I2
    M12 = m2 * (lc2 ** 2 + l1 * lc2 * c2) + I2
    M22 = m2 * lc2 ** 2 + I2
    hh = -m2 * l1 * lc2 * sp.sin(q2)
    G1 = (m1 * lc1 + m2 * l1) * g * sp.cos(q1) + m2 * lc2 * g * sp.cos(q1 + q2)
    G2 = m2 * lc2 * g * sp.cos(q1 + q2)
    tau1 = M11 * qdd1 + M12 * qdd2 + hh * qd2 * qd1 + hh * (qd1 + qd2) * qd2 + G1
    tau2 = M12 * qdd1 + M22 * qdd2 - hh * qd1 ** 2 + G2
    for convention in ("modified", "standard"):
        tau = tau_ne(planar_2r(convention))
        assert vanishes(tau[0] - tau1), convention
        assert vanishes(tau[1] - tau2), convention


def test_scara_vertical_joint_force_is_mass_times_acceleration_minus_weight():
    # z_2 points down (alpha_2 = pi), so gravity pulls along +d3: tau3 = m3 d3_ddot - m3 g,
    # whatever the arm's rotation (the prismatic axis stays vertical).
    tau = tau_ne(scara_rrp_standard())
    assert vanishes(tau[2] - (m3 * R("d3_ddot") - m3 * g))


def test_newton_euler_agrees_with_euler_lagrange_on_standard_rrp():
    robot = scara_rrp_standard()
    assert all(vanishes(a - b) for a, b in zip(tau_ne(robot), tau_el(robot)))


def test_newton_euler_agrees_with_euler_lagrange_on_planar_elbow():
    for convention in ("modified", "standard"):
        robot = planar_2r(convention)
        assert all(vanishes(a - b) for a, b in zip(tau_ne(robot), tau_el(robot)))


def test_tool_pushing_sideways_needs_lever_times_force():
    # The tip pushes the environment with F along y (perpendicular to the link): tau = L F.
    F, L = P("F"), P("L")
    for convention in ("modified", "standard"):
        robot = pointer(convention, [0, F, 0])
        assert sp.simplify(tau_ne(robot)[0] - L * F) == 0, convention
        assert sp.simplify(tau_el(robot)[0] - L * F) == 0, convention
    # Pushing along the link itself needs no torque.
    assert sp.simplify(tau_ne(pointer("modified", [F, 0, 0]))[0]) == 0


def test_records_the_sources_first_outward_step_for_a_revolute_joint():
    robot = e10_robot()
    ne = newton_euler(robot, forward_kinematics(robot))
    step = next(s for s in ne.steps if s.key == "ne.outward.omega.revolute")
    assert dict(step.labels) == {"i": "2", "p": "1"}
    assert step.result == V([0, 0, R("theta2_dot")])
    assert step.forms[0].doit() == step.result     # the substituted form evaluates to it
