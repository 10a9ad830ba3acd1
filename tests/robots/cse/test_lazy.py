"""The CSE form builds its model once and expands a quantity only when it is read: the compact
JSON expands nothing, the numbers from the symbolic blocks equal a model built with the values
baked in, and a pickled solution carries the blocks, not the expansions."""

import random

import sympy as sp

from robodyn.solvers.pickling import dumps, loads
from robodyn.solvers.robots.cse.lazy import LazyResults
from robodyn.solvers.robots.cse.model import fast_model
from robodyn.solvers.robots.cse.steps import cse_results
from robodyn.solvers.serialize import solution_to_data
from robodyn.solvers.steps import Solution

from support.textbook_robots import planar_2r


def _unit_values(robot):
    values = {symbol: sp.Rational(k + 2, 3) for k, symbol in enumerate(sorted(
        robot.links[0].inertia.free_symbols | robot.links[1].inertia.free_symbols, key=str))}
    values.update({sp.Symbol(n): sp.Rational(k + 1, 7) for k, n in
                   enumerate(("l1", "lc1", "lc2", "m1", "m2"))})
    values[sp.Symbol("g")] = sp.Float(9.81)
    return values


def test_numbers_from_the_symbolic_blocks_equal_a_model_built_with_the_values():
    robot = planar_2r("standard")
    values = _unit_values(robot)
    _, _, _, numeric = cse_results(robot, values, tau=True, matrices=True)
    baked = fast_model(robot, values)   # the values put into the robot before the recursion
    rng = random.Random(3)
    states = [{s: rng.uniform(-2, 2) for s in (*robot.q, *robot.qd, *robot.qdd)} for _ in range(3)]
    for quantity in ("tau", "M", "C", "G"):
        ours, theirs = numeric[quantity], getattr(baked, quantity).expanded()
        assert not ours.free_symbols - set(robot.q) - set(robot.qd) - set(robot.qdd), quantity
        for state in states:
            difference = (ours - theirs).xreplace(state)
            assert all(abs(float(e)) < 1e-9 for e in difference), quantity


def test_the_compact_json_expands_nothing_and_reading_a_key_expands_that_one():
    robot = planar_2r("modified")
    results, steps, notes, numeric = cse_results(robot, _unit_values(robot), tau=True, matrices=True)
    assert isinstance(results, LazyResults) and list(results) == ["tau", "M", "C", "G", "cse"]
    solution = Solution(None, results, tuple(steps), numeric, tuple(notes))
    assert solution.results is results   # kept as it is: a copy would expand every block
    assert not results._expanded and not numeric._expanded
    M = results["M"]
    assert set(results._expanded) == {"M"} and M.shape == (2, 2)
    assert sp.simplify(M - M.T) == sp.zeros(2, 2)


def test_a_pickled_lazy_mapping_carries_the_blocks_not_the_expansions():
    robot = planar_2r("standard")
    results, *_ = cse_results(robot, {}, tau=True, matrices=True)
    before = results["C"]
    back = loads(dumps(results))
    assert not back._expanded and list(back) == list(results)
    assert sp.expand(back["C"] - before) == sp.zeros(2, 2)
    assert back.mapped(lambda key, value: 2 * value)["G"] == 2 * results["G"]


def test_solution_to_data_on_a_lazy_solution_reads_no_expansion(tmp_path):
    from pathlib import Path
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.solve import solve
    root = Path(__file__).resolve().parents[3]
    solution = solve(load_exercise(root / "exercises" / "robots" / "stanford.yaml"), form="cse")
    data = solution_to_data(solution)
    assert data["expanded"] is False and set(data["results"]) >= {"cse"}
    assert not solution.results._expanded and not solution.numeric._expanded
