"""The CSE form as a solution's results and steps: temporaries renamed for reading, the
expanded results equal to the readable path's, numbers when values are given."""

import sympy as sp

from robodyn.solvers.robots.cse.steps import cse_results
from robodyn.solvers.robots.newton_euler import newton_euler
from robodyn.solvers.robots.kinematics import forward_kinematics
from robodyn.solvers.robots.simplify import vanishes

from support.textbook_robots import planar_2r


def test_the_cse_form_expands_to_the_newton_euler_torques():
    robot = planar_2r("standard")
    results, steps, notes, numeric = cse_results(robot, {}, tau=True, matrices=True)
    expected = newton_euler(robot, forward_kinematics(robot)).tau
    assert all(vanishes(a - b) for a, b in zip(results["tau"], expected))
    assert set(results["cse"]) == {"tau", "M", "C", "G"} and numeric == {}
    assert [step.key for step in steps] == ["section.fast.cse", "fast.block.tau", "fast.block.M",
                                            "fast.block.C", "fast.block.G"]
    assert [note.key for note in notes] == ["note.cse_form"]
    temporaries = [str(lhs) for lhs, _ in results["cse"]["tau"]["temporaries"]]
    assert temporaries and all(name.startswith("t") and name[1:].isdigit() for name in temporaries)


def test_only_what_is_wanted_and_numbers_with_values():
    robot = planar_2r("modified")
    values = {symbol: 1 for symbol in robot.links[0].inertia.free_symbols | robot.links[1].inertia.free_symbols}
    values.update({sp.Symbol(n): 1 for n in ("l1", "lc1", "lc2", "m1", "m2", "g")})
    results, steps, _, numeric = cse_results(robot, values, tau=False, matrices=True)
    assert "tau" not in results and set(numeric) == {"M", "C", "G"}
    # M at q2 = 0 for unit parameters: M11 = 1 + 1*(1 + 1 + 2) + 2 = 7 (Spong's closed form)
    M = numeric["M"].subs(sp.Symbol("theta2", real=True), 0)
    assert sp.simplify(M[0, 0]) == 7
