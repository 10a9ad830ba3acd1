"""The readable path's fast algebra gives sympy's own answers, structure and all.

expand_polynomial against sympy.expand and _factor_terms against sympy.factor_terms
(compared by srepr: the same tree, not merely equal values), on the kinds of expressions
the dynamics produce and on those it hands back. The factoring: tests/robots/test_factoring.py.
"""

from __future__ import annotations

import pytest
import sympy as sp

from robodyn.solvers.robots.expansion import expand_collected, expand_polynomial, expanded_derivative
from robodyn.solvers.robots.simplify import _content_primitive, _factor_terms

a, b, x, y = sp.symbols("a b x y", positive=True)
t1, t2, t3 = sp.symbols("theta1 theta2 theta3", real=True)
c1, s2, c23 = sp.cos(t1), sp.sin(t2), sp.cos(t2 + t3)
r3 = sp.sqrt(3)

EXPRESSIONS = [
    (a + b * s2) ** 2 * (x - c1) + sp.Rational(3, 4) * y,
    (r3 * a / 2 - b / 2) * (r3 * x + y) * c23,                      # sqrt(3)² must become 3
    (r3 * a + 1) ** 3 + (r3 * x - y) * (r3 * x + y) - 3 * x ** 2,    # sqrt(3)³, terms that cancel
    (sp.sqrt(2) * a + r3) * (sp.sqrt(2) + r3 * b),                   # two roots: sympy folds them
    sp.sin(2 * (t2 + t3)) * (a + b) - x * sp.cos(2 * (t1 - t2)),    # function arguments expanded
    (a * c1 + b) * (a * c1 - b) + c1 ** 2 * (x + 1) ** 3,
    -(a - b) * (x + y) / 3 + 2,
    a * x + b * y,                                                   # already expanded
    sp.Integer(5), a, -a,
    (a + 0.5 * b) * x,                                               # a float: sympy expands
    (a + b) / (x + 1),                                               # not a polynomial
    sp.sqrt(a + b) * (x + y),
]


@pytest.mark.parametrize("expr", EXPRESSIONS, ids=range(len(EXPRESSIONS)))
def test_expand_polynomial_is_sympy_expand_structurally(expr):
    assert sp.srepr(expand_polynomial(expr)) == sp.srepr(sp.expand(expr))


@pytest.mark.parametrize("expr", EXPRESSIONS, ids=range(len(EXPRESSIONS)))
@pytest.mark.parametrize("variable", [t2, t1, a], ids=["theta2", "theta1", "a"])
def test_expanded_derivative_is_sympy_expand_of_diff_structurally(expr, variable):
    expected = sp.expand(sp.diff(expr, variable))
    assert sp.srepr(expanded_derivative(expr, variable)) == sp.srepr(expected)


@pytest.mark.parametrize("expr", EXPRESSIONS, ids=range(len(EXPRESSIONS)))
def test_expand_collected_is_the_expansion_split_by_the_chosen_factors(expr):
    # Collected by x and y (as readable() collects by joint rates): the same products as
    # splitting each term of sympy's expansion, term by term.
    by = frozenset([x, y])
    expected: dict = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        chosen = [f for f in sp.Mul.make_args(term) if f.as_base_exp()[0] in by]
        others = [f for f in sp.Mul.make_args(term) if f.as_base_exp()[0] not in by]
        expected.setdefault(sp.Mul(*chosen), []).append(sp.Mul(*others))
    found = expand_collected(expr, by)
    if found is None:   # not read by the ring (two roots, a float, ...): readable() splits
        return          # sympy's expansion instead
    assert {sp.srepr(k): sorted(map(sp.srepr, v)) for k, v in found.items()} \
        == {sp.srepr(k): sorted(map(sp.srepr, v)) for k, v in expected.items()}


FACTORED = [
    a * x * c1 + a * y * c1 - 2 * b * c1 / 3,
    (a + b) * c23 + x * s2 / 2 + r3 * y * (a + x) / 4,
    -(2 * a + 2 * b) * s2 / 3 + (x - y) * (a * c1 - b),
    a ** 2 + 2 * a * b + b ** 2,
]


@pytest.mark.parametrize("expr", FACTORED, ids=range(len(FACTORED)))
def test_cached_factor_terms_is_sympy_factor_terms_structurally(expr):
    assert sp.srepr(_factor_terms(expr)) == sp.srepr(sp.factor_terms(expr))


@pytest.mark.parametrize("expr", FACTORED + EXPRESSIONS[:8], ids=range(len(FACTORED) + 8))
def test_cached_content_primitive_is_sympys_structurally(expr):
    expected = expr.as_content_primitive(radical=False, clear=False)
    assert sp.srepr(_content_primitive(expr)) == sp.srepr(expected)
