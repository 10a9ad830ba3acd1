"""Canonical products and sums: the very objects sympy builds, for every shape the program makes.

Equality here is sympy's structural ``==`` plus the args in the same order (``srepr``), so a
name lookup keyed by the expression finds what sympy's own arithmetic would have made.
"""

import random
from pathlib import Path

import pytest
import sympy as sp

import robodyn.solvers.robots.cse.program as program_module
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.robots.cse import canonical
from robodyn.solvers.robots.cse.canonical import negative, product, total
from robodyn.solvers.robots.cse.model import fast_model

ROOT = Path(__file__).resolve().parents[3]
x, y, z, w = sp.symbols("x y z w", real=True)
t = sp.Symbol("theta2", real=True)
half, third = sp.Rational(1, 2), sp.Rational(-1, 3)


def same(ours, sympys):
    assert sp.srepr(ours) == sp.srepr(sympys)
    assert hash(ours) == hash(sympys)


@pytest.mark.parametrize("a, b", [
    (half, x), (x, half), (third, 3 * x * y), (3 * x * y, sp.Rational(1, 3)),   # coefficient to one
    (x, y), (y, x), (w, x), (x, x),                       # x*x is x**2
    (2 * x, 3 * y), (-x, y * z), (x * y, x),             # a shared base: sympy merges powers
    (sp.cos(t), x), (x ** 2, y), (half, x + y),           # a number over a sum: distributed
    (x, y + z), (sp.sqrt(2), x), (sp.sqrt(2) * x, y), (half, sp.sqrt(2)),
    (sp.S.NegativeOne, x - y), (-2 * x, -3 * x * y), (sp.Rational(2, 3), sp.Rational(3, 2)),
])
def test_product_is_sympys_product(a, b):
    same(product(a, b), a * b)


@pytest.mark.parametrize("terms", [
    [x, y], [y, x], [x, -x], [2 * x, 3 * x], [x * y, -x * y, z], [half, x, third],
    [x + y, z], [x + y, -x - y], [x + 1, 2 * y, sp.S.NegativeOne], [sp.cos(t) * x, x * sp.cos(t), y ** 2],
    [sp.sqrt(2), x], [sp.sqrt(2) * x, x], [x * (y + z), w], [3 * x * y, -x * y * 3, sp.Integer(2)],
])
def test_total_is_sympys_sum(terms):
    same(total(terms), sp.Add(*terms))


@pytest.mark.parametrize("a", [x, -x, 2 * x * y, x + y, x - 2 * y * z + 3, sp.cos(t), x ** 2])
def test_negative_is_sympys_negation(a):
    same(negative(a), -a)


def test_random_monomials_multiply_and_add_as_sympy_does():
    rng = random.Random(15)
    atoms = [x, y, z, w, t, sp.cos(t), sp.sin(t), x ** 2]
    numbers = [sp.Rational(p, q) for p in (-3, -1, 1, 2, 5) for q in (1, 2, 7)]

    def monomial():
        shape = rng.random()
        if shape < 0.2:
            return rng.choice(numbers)
        factors = rng.sample(atoms, rng.randint(1, 3))
        if shape < 0.6:
            factors.append(rng.choice(numbers))
        return sp.Mul(*factors)

    for _ in range(400):
        a, b = monomial(), monomial()
        if a != 0 and b != 0 and a != 1 and b != 1:
            same(product(a, b), a * b)
        terms = [monomial() for _ in range(rng.randint(2, 5))]
        same(total(terms), sp.Add(*terms))
        same(negative(terms[0]), -terms[0])


def _checked(fast, slow):
    def check(*args):
        ours = fast(*args)
        same(ours, slow(*args))
        return ours
    return check


@pytest.mark.parametrize("path", ["robots/puma560.yaml", "robots/stanford.yaml",
                                  "robots/panda.yaml", "robots/rrr-generic-tool.yaml",
                                  "unidad05/u05-e10.yaml", "unidad05/u05-e11.yaml"])
def test_every_operation_of_a_whole_model_equals_sympys(monkeypatch, path):
    """Numeric (Puma, Stanford), symbolic with a 30° twist (√3) and prismatic joints."""
    calls = []
    for name, slow in (("product", lambda a, b: a * b), ("total", lambda terms: sp.Add(*terms)),
                       ("negative", lambda a: -a)):
        fast = getattr(canonical, name)

        def counted(*args, _fast=fast):
            calls.append(1)
            return _fast(*args)
        monkeypatch.setattr(program_module, name, _checked(counted, slow))
    problem = load_exercise(ROOT / "exercises" / path).problem
    fast_model(problem.robot, problem.values)
    assert len(calls) > 200   # the checks really ran
