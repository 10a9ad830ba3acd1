"""The one exact zero test of trigonometric polynomials, and the sin² reduction."""

from __future__ import annotations

import pytest
import sympy as sp

from robodyn.solvers.expressions.trig import canonical, reduce_sin_squares, vanishes
from robodyn.solvers.robots.simplify import vanishes as robots_vanishes

a, b, c = sp.symbols("a b c", real=True)
m, L = sp.symbols("m L", positive=True)
s, co = sp.sin, sp.cos


@pytest.mark.parametrize("identity", [
    s(a) ** 2 + co(a) ** 2 - 1,
    s(a + b) - s(a) * co(b) - co(a) * s(b),
    co(a + b + c) - (co(a + b) * co(c) - s(a + b) * s(c)),
    s(2 * a) - 2 * s(a) * co(a),
    m * L ** 2 * (s(a) ** 4 - co(a) ** 4) - m * L ** 2 * (s(a) ** 2 - co(a) ** 2),
    (s(a) ** 2 + co(a) ** 2) ** 3 - 1,
])
def test_identities_vanish(identity):
    assert vanishes(identity) is True
    assert canonical(identity) == 0


@pytest.mark.parametrize("expression", [
    s(a) ** 2 + co(a) ** 2,
    s(a + b) - s(a) * co(b),
    m * s(a) ** 2 - m * co(a) ** 2,
    L * co(a) - L * s(a),
    m,
])
def test_non_identities_do_not_vanish(expression):
    assert vanishes(expression) is False


def test_the_canonical_form_has_sine_degree_at_most_one():
    form = canonical(s(a) ** 3 * co(b) + co(a) ** 2)
    # s³ = s (1 - c²): no sine power above one survives, and the value is unchanged
    assert all(power < 2 for atom, power in form.as_powers_dict().items() if "s_" in str(atom))
    assert form.subs({sym: sp.Rational(1, 3) for sym in form.free_symbols}) != 0


def test_robots_simplify_uses_the_same_test():
    assert robots_vanishes is vanishes


def test_reduce_sin_squares_writes_even_sine_powers_with_cosines():
    assert reduce_sin_squares(m * s(a) ** 2) == sp.expand(m - m * co(a) ** 2)
    assert reduce_sin_squares(s(a) ** 3) == sp.expand(s(a) - s(a) * co(a) ** 2)
    assert reduce_sin_squares(m * s(a) ** 2 + m * co(a) ** 2) == m
    assert reduce_sin_squares(co(a) * L) == co(a) * L
