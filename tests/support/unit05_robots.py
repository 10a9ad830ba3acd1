"""The seed's robots of exercises 10 (Tabla 01, PRR) and 11 (Tabla 5-06, RRRR) built as models."""

import sympy as sp

from robodyn.solvers.exercise.model import Exercise, Link, Robot, RobotProblem, Text, Tool

P = lambda name: sp.Symbol(name, positive=True)   # noqa: E731 - lengths, masses, inertias
R = lambda name: sp.Symbol(name, real=True)       # noqa: E731 - joint variables
c, s = sp.cos, sp.sin
d1, t1, t2, t3, t4 = R("d1"), R("theta1"), R("theta2"), R("theta3"), R("theta4")
L1, L2, L3, L4, Le, l1, l2, l3, l4, g = (P(n) for n in "L1 L2 L3 L4 Le l1 l2 l3 l4 g".split())
m1, m2, m3, m4 = (P(f"m{i}") for i in range(1, 5))
Z = sp.Integer(0)


def _diag(*names):
    return sp.ImmutableMatrix(sp.diag(*[P(n) for n in names]))


def e10_robot() -> Robot:
    """Tabla 01: P, R, R and the tool row e (modified DH)."""
    v = sp.ImmutableMatrix
    links = (
        Link("prismatic", d1, Z, L1, d1, Z, Z, m1, v([0, 0, -l1]), _diag("Ix1", "Iy1", "Iz1")),
        Link("revolute", t2, -sp.pi / 2, Z, L2, t2, Z, m2, v([0, 0, -l2]), _diag("Ix2", "Iy2", "Iz2")),
        Link("revolute", t3, sp.pi / 2, Z, L3, t3, Z, m3, v([0, 0, l3]), _diag("Ix3", "Iy3", "Iz3")),
    )
    return Robot("modified", links, v([-g, 0, 0]), Tool(Z, Z, Le, Z))


def e11_robot() -> Robot:
    """Tabla 5-06: four revolute joints (modified DH), centres of mass of Fig. 6."""
    v = sp.ImmutableMatrix
    rows = [(Z, Z, L1, t1, [L2, 0, -L1]), (sp.pi / 2, L2, Z, t2, [l2, 0, 0]),
            (Z, L3, Z, t3, [l3, 0, 0]), (-sp.pi / 2, L4, Z, t4, [l4, 0, 0])]
    links = tuple(Link("revolute", q, alpha, a, d, q, Z, P(f"m{i}"), v(com),
                       _diag(f"Ixx{i}", f"Iyy{i}", f"Izz{i}"))
                  for i, (alpha, a, d, q, com) in enumerate(rows, start=1))
    return Robot("modified", links, v([0, 0, -g]))


def exercise(robot: Robot, method: str, **kw) -> Exercise:
    return Exercise("test", None, Text("t"), Text("s"), "robot", RobotProblem(robot, method, **kw))
