"""The quiet cross-check's exact methods (solvers/robots/cross_check.py): its Newton-Euler and
Euler-Lagrange τ, computed in the ring, are the sympy methods' τ for robots of both
conventions, both joint kinds and with a tool wrench; a wrong τ is caught; a robot outside
the ring (an angle offset of π/6) is still checked, by sympy."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.exercise.model import Link, Robot, Tool
from robodyn.solvers.robots import solve_robot
from robodyn.solvers.robots.cross_check import (Unreadable, _ring_of, euler_lagrange_tau,
                                                methods_agree, newton_euler_tau)
from robodyn.solvers.robots.drive import tool_wrench_torque
from robodyn.solvers.robots.euler_lagrange import euler_lagrange
from robodyn.solvers.robots.kinematics import forward_kinematics
from robodyn.solvers.robots.newton_euler import newton_euler
from support.textbook_robots import V, Z, g, m1, m2, planar_2r, q1, scara_rrp_standard
from support.unit05_robots import e10_robot, exercise

P = lambda name: sp.Symbol(name, positive=True)   # noqa: E731


def _pushing(convention: str) -> Robot:
    """Spong's planar elbow with a tool 0.1 beyond the last frame, pushing with a symbolic
    force and moment (the tool wrench starts the inward pass and adds J_eᵀ w to EL's τ)."""
    arm = planar_2r(convention)
    force, moment = V([P("Fx"), 0, P("Fz")]), V([0, P("My"), P("Mz")])
    return Robot(convention, arm.links, arm.gravity, Tool(Z, P("le"), Z, Z), force, moment)


def _polar_rp_modified() -> Robot:
    """A revolute base and a radial slide (Craig's DH): the slide's rate crosses ω (2 ω × ḋ z)."""
    d2 = sp.Symbol("d2", real=True)
    inertia = V(sp.diag(P("I2x"), P("I2y"), P("I2z")))
    links = (planar_2r("modified").links[0],
             Link("prismatic", d2, -sp.pi / 2, Z, d2, Z, Z, m2, V([0, P("r2"), -P("lc2")]), inertia))
    return Robot("modified", links, V([0, 0, -g]))


def _cylindrical_rpp_standard() -> Robot:
    """The course's cylindrical R P P arm (standard DH), the radial slide crossing ω."""
    path = Path(__file__).resolve().parents[2] / "exercises" / "course" / "c09-rpp-cylindrical.yaml"
    return load_exercise(path).problem.robot


ROBOTS = {
    "polar RP, modified (radial slide)": _polar_rp_modified(),
    "cylindrical RPP, standard (course exercise 9)": _cylindrical_rpp_standard(),
    "planar 2R, modified": planar_2r("modified"),
    "planar 2R, standard": planar_2r("standard"),
    "SCARA RRP, standard (prismatic, twist pi)": scara_rrp_standard(),
    "PRR, modified (seed exercise 10)": e10_robot(),
    "2R with a tool wrench, modified": _pushing("modified"),
    "2R with a tool wrench, standard": _pushing("standard"),
}


def _differences(ring, exact, tau) -> list:
    return [ring.reduced_terms(ring.read(t) - e) for t, e in zip(tau, exact)]


@pytest.mark.parametrize("robot", ROBOTS.values(), ids=ROBOTS.keys())
def test_exact_methods_give_the_sympy_methods_tau(robot):
    kin = forward_kinematics(robot)
    wrench = tool_wrench_torque(robot, kin)
    ne, el = newton_euler(robot, kin, detailed=False).tau, euler_lagrange(robot, kin, detailed=False).tau
    ring = _ring_of(robot, kin, [ne, el] + ([wrench] if wrench is not None else []))
    assert _differences(ring, newton_euler_tau(ring, robot, kin), ne) == [{}] * len(ne)
    assert _differences(ring, euler_lagrange_tau(ring, robot, kin, wrench), el) == [{}] * len(el)
    assert methods_agree(robot, kin, ne, "newton-euler", wrench) is True
    assert methods_agree(robot, kin, el, "euler-lagrange", wrench) is True


def test_a_wrong_tau_is_caught_whichever_method_is_shown():
    robot = planar_2r("modified")
    kin = forward_kinematics(robot)
    tau = newton_euler(robot, kin, detailed=False).tau
    # a Coriolis term with half its coefficient, and a gravity term with the wrong sine
    slip = V([m2 * robot.qd[0] * robot.qd[1] / 2, 0])
    assert methods_agree(robot, kin, tau + slip, "newton-euler", None) is False
    assert methods_agree(robot, kin, tau + slip, "euler-lagrange", None) is False
    assert methods_agree(robot, kin, tau.subs(sp.cos(q1), sp.sin(q1)), "newton-euler", None) is False


def test_a_robot_outside_the_ring_is_checked_by_sympy():
    arm = planar_2r("modified")
    first = arm.links[0]
    offset = Link("revolute", q1, Z, Z, Z, q1 + sp.pi / 6, sp.pi / 6, m1, first.com, first.inertia)
    robot = Robot("modified", (offset, arm.links[1]), V([0, -g, 0]))
    kin = forward_kinematics(robot)
    with pytest.raises(Unreadable):
        methods_agree(robot, kin, newton_euler(robot, kin, detailed=False).tau, "newton-euler", None)
    for method in ("newton-euler", "euler-lagrange"):   # the other one through sympy
        solution = solve_robot(exercise(robot, method, want=("dynamics",)))
        assert solution.results["methods_agree"] is True
