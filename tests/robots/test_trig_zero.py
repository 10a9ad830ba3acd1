"""The ring zero test of the robots' cross-checks against the general one
(solvers/expressions/trig.py) and against identities known by hand."""

from __future__ import annotations

import pytest
import sympy as sp

from robodyn.solvers.expressions.trig import vanishes
from robodyn.solvers.robots.trig_zero import identically_zero

a, b, c = sp.symbols("a b c", real=True)
m, L = sp.symbols("m L", positive=True)
s, co = sp.sin, sp.cos
r3 = sp.sqrt(3)


@pytest.mark.parametrize("identity", [
    s(a) ** 2 + co(a) ** 2 - 1,
    s(a + b) - s(a) * co(b) - co(a) * s(b),
    co(a - b) - co(a) * co(b) - s(a) * s(b),
    co(a + b + c) - (co(a + b) * co(c) - s(a + b) * s(c)),
    s(2 * (a + b)) - 2 * s(a + b) * co(a + b),
    s(3 * a - 2 * b) - sp.expand_trig(s(3 * a - 2 * b)),
    m * L ** 2 * (s(a) ** 4 - co(a) ** 4) - m * L ** 2 * (s(a) ** 2 - co(a) ** 2),
    (s(a) ** 2 + co(a) ** 2) ** 3 - 1,
    # a 30° twist: cos 30° = √3/2, (√3 s/2)² = 3 s²/4
    4 * (r3 * s(a) / 2) ** 2 - 3 + 3 * co(a) ** 2,
    r3 * (r3 * a - 1) - 3 * a + r3,
    # outside the ring reading (a constant offset, a float): the general test decides
    s(a + sp.pi / 6) - r3 * s(a) / 2 - co(a) / 2,
    sp.Float(1.5) * a - sp.Rational(3, 2) * a,
    sp.S.Zero,
])
def test_identities_are_zero(identity):
    assert identically_zero(identity) is True


@pytest.mark.parametrize("expression", [
    s(a) ** 2 + co(a) ** 2,
    s(a + b) - s(a) * co(b),
    m * s(a) ** 2 - m * co(a) ** 2,
    L * co(a) - L * s(a),
    r3 * s(a) - s(a),
    s(2 * a) - s(a) * co(a),
    a * s(a) - s(a) * co(a),
    m,
    s(a + sp.pi / 6) - r3 * s(a) / 2,
])
def test_non_identities_are_not_zero(expression):
    assert identically_zero(expression) is False


def test_it_agrees_with_the_general_test_on_random_trig_polynomials():
    # Random sums of products of sines and cosines of single and combined angles, with
    # and without the s² + c² = 1 identity added: both tests must give the same verdict.
    import random
    rng = random.Random(15)
    atoms = [s(a), co(a), s(b), co(b), s(a + b), co(a - b), s(2 * a), co(a + b + c), m, L, r3]
    for _ in range(40):
        expr = sum((rng.randint(-3, 3) * sp.Mul(*rng.sample(atoms, rng.randint(1, 4)))
                    for _ in range(rng.randint(1, 5))), sp.S.Zero)
        for candidate in (expr, expr - sp.expand(sp.expand_trig(expr)),
                          expr * (s(c) ** 2 + co(c) ** 2) - expr):
            assert identically_zero(candidate) is vanishes(candidate), candidate
