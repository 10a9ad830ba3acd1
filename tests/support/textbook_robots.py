"""Textbook robots built directly as models (no YAML): Spong's planar elbow in both DH
conventions, a standard-DH SCARA-like RRP arm, a massless pointer pushing with its tool."""

import sympy as sp

from robodyn.solvers.exercise.model import Link, Robot, Tool
from robodyn.solvers.robots.euler_lagrange import euler_lagrange
from robodyn.solvers.robots.kinematics import forward_kinematics
from robodyn.solvers.robots.newton_euler import newton_euler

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


def pointer(convention: str, force) -> Robot:
    """A massless one-link pointer of length L whose tool tip pushes with ``force``."""
    L = P("L")
    if convention == "modified":
        link = Link("revolute", q1, Z, Z, Z, q1, Z, Z, V([0, 0, 0]), V(sp.zeros(3)))
        tool = Tool(Z, L, Z, Z)
    else:
        link = Link("revolute", q1, Z, L, Z, q1, Z, Z, V([0, 0, 0]), V(sp.zeros(3)))
        tool = Tool(Z, Z, Z, Z)
    return Robot(convention, (link,), V([0, 0, -g]), tool, tool_force=V(force))
