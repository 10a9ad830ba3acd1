"""Recursive Newton-Euler: closed forms, both DH conventions, prismatic joints, tool wrench,
and agreement with Euler-Lagrange (symbolically, exactly)."""

import sympy as sp

from robodyn.solvers.euler_lagrange import euler_lagrange
from robodyn.solvers.kinematics import forward_kinematics
from robodyn.solvers.model import Link, Robot, Tool
from robodyn.solvers.newton_euler import newton_euler
from robodyn.solvers.readable import vanishes

P = lambda name: sp.Symbol(name, positive=True)   # noqa: E731
R = lambda name: sp.Symbol(name, real=True)       # noqa: E731
Z = sp.Integer(0)
V = sp.ImmutableMatrix
q1, q2, d3 = R("theta1"), R("theta2"), R("d3")
l1, l2, lc1, lc2, m1, m2, m3, g, h = (P(n) for n in "l1 l2 lc1 lc2 m1 m2 m3 g h".split())
I1, I2 = P("I1z"), P("I2z")


def _inertia(i):
    return V(sp.diag(P(f"I{i}x"), P(f"I{i}y"), P(f"I{i}z")))


def planar_2r(convention: str) -> Robot:
    """Spong's planar elbow arm in the x-y plane, gravity along -y."""
    if convention == "modified":
        links = (Link("revolute", q1, Z, Z, Z, q1, Z, m1, V([lc1, 0, 0]), _inertia(1)),
                 Link("revolute", q2, Z, l1, Z, q2, Z, m2, V([lc2, 0, 0]), _inertia(2)))
    else:   # frame i at the far end of link i: the centre of mass is lc_i - l_i behind it
        links = (Link("revolute", q1, Z, l1, Z, q1, Z, m1, V([lc1 - l1, 0, 0]), _inertia(1)),
                 Link("revolute", q2, Z, l2, Z, q2, Z, m2, V([lc2 - l2, 0, 0]), _inertia(2)))
    return Robot(convention, links, V([0, -g, 0]))


def scara_rrp_standard() -> Robot:
    """A SCARA-like R R P arm in standard DH: alpha_2 = pi points z_2 down, d3 slides along it."""
    a1, a2 = P("a1"), P("a2")
    inertia3 = V([[P("I3x"), P("I3xy"), 0], [P("I3xy"), P("I3y"), 0], [0, 0, P("I3z")]])
    links = (Link("revolute", q1, Z, a1, h, q1, Z, m1, V([-a1 / 2, 0, 0]), _inertia(1)),
             Link("revolute", q2, sp.pi, a2, Z, q2, Z, m2, V([-a2 / 2, 0, P("r2")]), _inertia(2)),
             Link("prismatic", d3, Z, Z, d3, Z, Z, m3, V([0, 0, -P("r3")]), inertia3))
    return Robot("standard", links, V([0, 0, -g]))


def tau_ne(robot):
    return newton_euler(robot, forward_kinematics(robot)).tau


def tau_el(robot):
    return euler_lagrange(robot, forward_kinematics(robot)).tau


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


def _pointer(convention: str, force) -> Robot:
    """A massless one-link pointer of length L whose tool tip pushes with ``force``."""
    L = P("L")
    if convention == "modified":
        link = Link("revolute", q1, Z, Z, Z, q1, Z, Z, V([0, 0, 0]), V(sp.zeros(3)))
        tool = Tool(Z, L, Z, Z)
    else:
        link = Link("revolute", q1, Z, L, Z, q1, Z, Z, V([0, 0, 0]), V(sp.zeros(3)))
        tool = Tool(Z, Z, Z, Z)
    return Robot(convention, (link,), V([0, 0, -g]), tool, tool_force=V(force))


def test_tool_pushing_sideways_needs_lever_times_force():
    # The tip pushes the environment with F along y (perpendicular to the link): tau = L F.
    F, L = P("F"), P("L")
    for convention in ("modified", "standard"):
        robot = _pointer(convention, [0, F, 0])
        assert sp.simplify(tau_ne(robot)[0] - L * F) == 0, convention
        assert sp.simplify(tau_el(robot)[0] - L * F) == 0, convention
    # Pushing along the link itself needs no torque.
    assert sp.simplify(tau_ne(_pointer("modified", [F, 0, 0]))[0]) == 0


def test_records_the_sources_first_outward_step_for_a_revolute_joint():
    from test_seed_robots import e10_robot
    robot = e10_robot()
    ne = newton_euler(robot, forward_kinematics(robot))
    step = next(s for s in ne.steps if s.key == "ne.outward.omega.revolute")
    assert dict(step.labels) == {"i": "2", "p": "1"}
    assert step.result == V([0, 0, R("theta2_dot")])
    assert step.forms[0].doit() == step.result     # the substituted form evaluates to it
