"""The readable path's factoring gives sympy.factor's own answer, structure and all
(compared by srepr), on the dynamics' kinds of coefficients and on random products."""

from __future__ import annotations

import random

import pytest
import sympy as sp

from sympy.core.exprtools import gcd_terms

from robodyn.solvers.robots.factoring import common_terms, factorization

a, b, x, y = sp.symbols("a b x y", positive=True)
t1, t2, t3 = sp.symbols("theta1 theta2 theta3", real=True)
c1, s2, c2, c23 = sp.cos(t1), sp.sin(t2), sp.cos(t2), sp.cos(t2 + t3)
r3 = sp.sqrt(3)

POLYNOMIALS = [
    -a * s2 * c1 - x * s2 * c1 - y * c1 * c2,                        # -(...)*cos(theta1)
    r3 * a * y / 2 - a * x / 2,                                       # a*(sqrt(3)*y - x)/2
    2 * a * s2 + 2 * x * s2 + 2 * y * c2,
    -a * b - a * x - a * y / 2 - r3 * a * s2 / 2,
    a * x - b * y + x * y,
    sp.Rational(3, 4) * a * b - sp.Rational(1, 2) * x,
    # real factorizations: a degree-1 split, a perfect square, both, a square with a root
    (a + b) * (x + y),
    -(b + y) * (a * c2 + x * c2 - y * s2),
    (a + b) ** 2,
    (x + y) ** 2 * (a * s2 - b) * c23,
    -(a + x) * (2 * r3 * a * s2 + 3 * y * c23 - r3 * x) / 2,
    r3 * a * x + 3 * a,                                              # √3 is a generator
    (a + x) ** 3 * (b - y) ** 2 / 5,
]


@pytest.mark.parametrize("poly", POLYNOMIALS, ids=range(len(POLYNOMIALS)))
def test_factorization_is_sympy_factor_structurally(poly):
    expanded = sp.expand(poly)
    assert sp.srepr(factorization(expanded)) == sp.srepr(sp.factor(expanded))


def test_factorization_of_random_products_is_sympy_factor_structurally():
    # Products of two or three small random polynomials in lengths, sines, cosines and √3,
    # with rational coefficients: every split (degree 1, repeated factors, no degree-1
    # generator at all) and every sign and content normalization is met.
    rng = random.Random(15)
    atoms = [a, b, x, y, s2, c2, c1, c23, r3]

    def small():
        return sum((sp.Rational(rng.randint(-4, 4), rng.choice((1, 2, 3)))
                    * sp.Mul(*rng.sample(atoms, rng.randint(1, 2))) for _ in range(rng.randint(1, 3))),
                   sp.S.Zero)

    for _ in range(60):
        poly = sp.expand(sp.Mul(*(small() ** rng.choice((1, 1, 2)) for _ in range(rng.randint(2, 3)))))
        found = factorization(poly)
        if found is None:
            assert not isinstance(poly, sp.Add) or len(poly.args) < 2
            continue
        assert sp.srepr(found) == sp.srepr(sp.factor(poly)), poly


def test_what_is_not_an_expanded_polynomial_is_left_to_sympy():
    assert factorization(a) is None
    assert factorization(a / (x + 1) + b) is None
    assert factorization(sp.Float(0.5) * a + b) is None


TERM_LISTS = [
    [a * x * c1, a * y * c1, -2 * b * c1 / 3],                     # a number and a factor shared
    [sp.Rational(3, 4) * (a + x) ** 2 * s2, sp.Rational(3, 2) * (a + x) * y],
    [x * sp.Mul(2, a + b, evaluate=False), 4 * y],                 # an Add base with content
    [r3 * a / 2, r3 * b / 4, x / 6],                               # the clear=False branch
    [s2 ** 2 * c1, s2 * c1 ** 3 * x, -s2 ** 3],
    [a * b, x * y],                                                # nothing shared
    [sp.Rational(1, 2) * a, sp.Rational(1, 2) * b],
    [sp.Mul(sp.Rational(-1, 3), a + b, evaluate=False) * x, 2 * x * y / 3],
]


@pytest.mark.parametrize("terms", TERM_LISTS, ids=range(len(TERM_LISTS)))
def test_common_terms_is_sympy_gcd_terms_structurally(terms):
    expected = gcd_terms(sp.Add._from_args(terms), isprimitive=True, clear=False, fraction=False)
    assert sp.srepr(common_terms(terms)) == sp.srepr(expected)


def test_common_terms_of_random_sums_is_sympy_gcd_terms_structurally():
    rng = random.Random(16)
    atoms = [a, b, x, y, s2, c2, c1 ** 2, r3, a + x, sp.Mul(3, b + y, evaluate=False)]
    for _ in range(80):
        terms = [sp.Rational(rng.randint(-6, 6) or 1, rng.choice((1, 2, 3, 4)))
                 * sp.Mul(*rng.sample(atoms, rng.randint(1, 4))) for _ in range(rng.randint(2, 5))]
        terms = [t for t in sp.Add(*terms).args] if isinstance(sp.Add(*terms), sp.Add) else terms
        if len(terms) < 2:
            continue
        expected = gcd_terms(sp.Add._from_args(terms), isprimitive=True, clear=False, fraction=False)
        assert sp.srepr(common_terms(terms)) == sp.srepr(expected), terms


def test_common_terms_leaves_denominators_and_single_terms_to_sympy():
    assert common_terms([a / x, b]) is None
    assert common_terms([a * b]) is None
    assert common_terms([sp.Float(0.5) * a, b]) is None
