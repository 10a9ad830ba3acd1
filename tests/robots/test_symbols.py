"""One walk over a robot's symbols and one substitution of values, shared by every path."""

import sympy as sp

from robodyn.solvers.robots.symbols import (by_name, exact, grouping_symbols, robot_symbols,
                                            substitute, substituted_robot)

from support.textbook_robots import I1, I2, g, l1, lc1, lc2, m1, m2, planar_2r, pointer, q1, q2


def test_every_symbol_of_the_planar_elbow_is_found_once():
    robot = planar_2r("modified")
    names = {symbol.name for symbol in robot_symbols(robot)}
    assert {"theta1", "theta2", "theta1_dot", "theta2_dot", "theta1_ddot", "theta2_ddot",
            "l1", "lc1", "lc2", "m1", "m2", "g", "I1z", "I2z"} <= names
    assert grouping_symbols(robot) == frozenset({m1, m2, g, I1, I2, sp.Symbol("I1x", positive=True),
                                                  sp.Symbol("I1y", positive=True),
                                                  sp.Symbol("I2x", positive=True),
                                                  sp.Symbol("I2y", positive=True)})


def test_the_tool_and_its_wrench_are_walked_too():
    robot = pointer("modified", [0, sp.Symbol("F", positive=True), 0])
    names = {symbol.name for symbol in robot_symbols(robot)}
    assert {"L", "F"} <= names


def test_values_are_matched_by_name_and_floats_become_exact():
    assert exact(0.4318) == sp.Rational(2159, 5000) and exact(2) == 2
    named = by_name({sp.Symbol("l1"): 0.5, "g": 9.81})
    assert named == {"l1": 0.5, "g": 9.81}
    assert substitute(l1 * g, {"l1": sp.Rational(1, 2)}) == g / 2
    robot = substituted_robot(planar_2r("modified"), {sp.Symbol("l1"): 0.5, sp.Symbol("m2"): 3})
    link2 = robot.links[1]
    assert link2.a == sp.Rational(1, 2) and link2.mass == 3
    assert robot.links[0].mass == m1 and robot.q == (q1, q2)     # the rest untouched
    assert lc1 in robot.links[0].com.free_symbols and lc2 in link2.com.free_symbols
