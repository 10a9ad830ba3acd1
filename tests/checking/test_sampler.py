"""The sampler: reproducible points in each symbol's domain, agreement relative to term size."""

from __future__ import annotations

import numpy as np
import sympy as sp

from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.checking.sampler import Sampler

m, L = sp.symbols("m L", positive=True)
x = sp.Symbol("x", real=True)
q = sp.Symbol("q", real=True)


def _key(name="e1"):
    return AnswerKey(name, "robot", {"m": m, "L": L, "x": x, "q": q}, {"tau": m * L * sp.cos(q)}, {}, {},
                     q=(q,), revolute=frozenset({q}))


def test_points_lie_in_each_domain_and_are_reproducible():
    sampler = Sampler(_key(), count=50)
    assert np.all((sampler.points[m].real >= 0.5) & (sampler.points[m].real <= 2.5))
    assert np.all(np.abs(sampler.points[x].real) <= 2.0)
    assert np.all(np.abs(sampler.points[q].real) <= np.pi)
    assert np.any(np.abs(sampler.points[q].real) > 2.0)   # a full turn, not [-2, 2]
    again = Sampler(_key(), count=50)
    assert np.array_equal(again.points[m], sampler.points[m])
    assert not np.array_equal(Sampler(_key("e2"), count=50).points[m], sampler.points[m])


def test_evaluate_gives_values_and_the_size_of_the_terms():
    sampler = Sampler(_key(), count=4)
    values, magnitudes = sampler.evaluate(sp.Add(m, -m, evaluate=False))
    assert np.allclose(values, 0) and np.allclose(magnitudes, 2 * np.abs(sampler.points[m]))
    values, _ = sampler.evaluate(sp.Rational(3, 2) * m ** 2)
    assert np.allclose(values, 1.5 * sampler.points[m] ** 2)


def test_same_compares_at_every_point_with_a_relative_tolerance():
    sampler = Sampler(_key(), count=6)
    assert sampler.same(m * L * (1 - sp.sin(q) ** 2), m * L * sp.cos(q) ** 2)
    assert not sampler.same(m * L, m * L * (1 + sp.Rational(1, 10 ** 6)))
    assert sampler.same(m * L * (1 + sp.Rational(1, 10 ** 12)), m * L)
    assert not sampler.same(sp.exp(sp.exp(sp.exp(100))), m)


def test_an_answer_whose_terms_overflow_never_agrees():
    sampler = Sampler(_key(), count=6)
    # (L/2 - m/2)**9801: its value is finite (near 0) but the size of its terms is inf,
    # which must not become an infinite tolerance
    huge = sp.Pow(L / 2 - m / 2, 9801)
    assert np.any(np.isinf(sampler.evaluate(huge)[1]))
    assert sampler.same(huge, m * L * sp.cos(q)) is False
    assert sampler.same(m * L * sp.cos(q) + huge, m * L * sp.cos(q)) is False
    assert sampler.same(m * L * sp.cos(q), m * L * sp.cos(q)) is True
