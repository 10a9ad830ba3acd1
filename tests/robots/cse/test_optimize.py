"""The post-pass on straight-line programs: same values, never more operations."""

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.robots.cse.model import _prepared, _with_drive, fast_tau
from robodyn.solvers.robots.cse.optimize import _cost, optimized
from robodyn.solvers.robots.cse.program import CSEBlock, Program, count_operations

EXERCISES = Path(__file__).resolve().parents[3] / "exercises"
a, b, c, x, y, z = sp.symbols("a b c x y z", real=True)


def run(block: CSEBlock, env: dict) -> list[float]:
    env = dict(env)
    for temp, expr in block.assignments:
        env[temp] = sp.Float(expr.xreplace(env).evalf(30), 30)
    return [float(e.xreplace(env)) for e in block.outputs]


@pytest.mark.parametrize("expr", [
    a - b, -a - b, -a * b - c, -2 * a - 3 * b, sp.Rational(2, 3) * a - 3 * b, -a, -2 * a,
    sp.Rational(-1, 7) * a, a * (b + c), -a * (b - c), a ** 2, 2 * a * b - c + 3, sp.sin(a) * b,
    -sp.sqrt(2) * a + b, x * y * z - sp.Rational(1, 3) * x * (y + 2 * z), sp.Integer(-3)])
def test_the_cost_is_sympys_count_of_the_floated_expression(expr):
    assert _cost(expr) == count_operations([expr])


def test_a_common_factor_comes_out_of_a_sum():
    # a x + a y + b: 2 MUL + 2 ADD -> a (x + y) + b: 1 MUL + 2 ADD.
    program = Program("t")
    s = program.name(a * x + a * y + b)
    block = optimized(program.block(sp.Matrix([s])))
    assert block.operations() == 3
    assert sp.expand(block.expanded()[0] - (a * x + a * y + b)) == 0


def test_a_negative_common_factor_comes_out_as_a_subtraction():
    # b - a x - a y: 2 MUL + 2 SUB -> b - a (x + y): MUL + ADD + SUB, not a negated sum.
    program = Program("t")
    s = program.name(b - a * x - a * y)
    block = optimized(program.block(sp.Matrix([s])))
    assert block.operations() == 3
    assert sp.expand(block.expanded()[0] - (b - a * x - a * y)) == 0


def test_a_temporary_read_once_joins_its_reader_where_a_factor_then_comes_out():
    # t = a x + b read as t + a y: 2 + 2 operations -> a (x + y) + b: 3.
    program = Program("t")
    t = program.name(a * x + b)
    u = program.name(t + a * y)
    block = optimized(program.block(sp.Matrix([u])))
    assert block.operations() == 3 and len(block.assignments) == 1
    assert sp.expand(block.expanded()[0] - (a * x + a * y + b)) == 0


def test_a_common_number_gets_a_temporary_for_the_sum_it_multiplies():
    # 0.3 x + 0.3 y - 0.7 z: 3 MUL + 2 ADD -> t = x + y; 0.3 t - 0.7 z: 1 ADD + 2 MUL + 1 SUB.
    program = Program("t")
    s = program.name(sp.Rational(3, 10) * (x + y) - sp.Rational(7, 10) * z)
    block = optimized(program.block(sp.Matrix([s])))
    assert block.operations() == 4 and len(block.assignments) == 2
    assert sp.expand(block.expanded()[0] - (sp.Rational(3, 10) * (x + y) - sp.Rational(7, 10) * z)) == 0


def test_a_scaled_temporary_folds_into_the_numbers_that_read_it():
    # t = x/2 read as 3 t and 5 t: three MUL -> 3/2 x and 5/2 x: two.
    program = Program("t")
    t = program.name(x / 2)
    u, v = program.name(3 * t + y), program.name(5 * t - z)
    block = optimized(program.block(sp.Matrix([u, v])))
    assert block.operations() == 4
    assert [e for _, e in block.assignments] == [3 * x / 2 + y, 5 * x / 2 - z]


def test_a_product_computed_twice_is_named_once():
    # a b + c and a b x: the shared a b costs one MUL instead of two.
    program = Program("t")
    u, v = program.name(a * b + c), program.name(a * b * x + y)
    block = optimized(program.block(sp.Matrix([u, v])))
    assert count_operations([a * b + c, a * b * x + y]) == 5 and block.operations() == 4
    assert block.expanded() == program.block(sp.Matrix([u, v])).expanded()


@pytest.mark.parametrize("name", ["puma560", "stanford", "panda"])
def test_the_optimized_tau_of_a_real_arm_equals_the_recursion_block(name):
    problem = load_exercise(EXERCISES / "robots" / f"{name}.yaml").problem
    block = fast_tau(problem.robot, problem.values)   # optimized
    robot, chain, minus_g, wrench = _prepared(problem.robot, problem.values)
    raw = chain.program.block(sp.Matrix(_with_drive(
        robot, chain.rne(robot.qd, None, robot.qdd, minus_g, wrench))))
    assert block.operations() <= raw.operations()
    rng = np.random.default_rng(3)
    for _ in range(3):
        env = {s: sp.Float(float(v), 30) for s, v in zip(
            (*robot.q, *robot.qd, *robot.qdd), rng.uniform(-2, 2, 3 * len(robot.q)))}
        np.testing.assert_allclose(run(block, env), run(raw, env), rtol=1e-12, atol=1e-12)
