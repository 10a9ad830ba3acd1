"""One definite integral of a body's integrand, term by term: exact rules for what bodies
integrate, sympy's ``integrate`` for anything else.

A body's integrand, expanded, is a sum of terms ``c * f(u)`` where ``c`` does not depend on the
coordinate ``u`` being integrated. By linearity each distinct ``f`` is integrated once:

- ``u**n`` (n = 0, 1, 2, ...): ``(b**(n+1) - a**(n+1)) / (n+1)``, whatever the bounds are
  (a cone's ``r`` runs up to ``R (1 - z/h)``);
- ``cos(u)**p * sin(u)**q`` over a whole turn (``b - a = 2 pi``): zero when p or q is odd,
  else ``2 pi (p-1)!! (q-1)!! / (p+q)!!`` (Wallis); over ``[0, pi/2]`` (a hemisphere's
  theta) ``B((p+1)/2, (q+1)/2) / 2``, and over ``[0, pi]`` (a sphere's) zero for odd p,
  else twice that;
- anything else (a wedge's angle, an exponential density, a square root, ...): sympy's
  ``integrate`` of that factor alone, remembered, so a solve asks it once per factor.

The result is the same number sympy's ``integrate`` gives for the whole integrand, in a
fraction of the time: ``integrate`` spends most of it looking for a method and simplifying
the bounds in, for integrands that are polynomials.

>>> import sympy as sp
>>> r, phi, z = sp.symbols("r phi z", real=True)
>>> R, h = sp.symbols("R h", positive=True)
>>> definite_integral(r**3 * sp.cos(phi)**2, (phi, 0, 2 * sp.pi))
pi*r**3
>>> sp.expand(definite_integral(r, (r, 0, R * (1 - z / h))))
R**2/2 - R**2*z/h + R**2*z**2/(2*h**2)
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

__all__ = ["definite_integral"]


def definite_integral(expr: sp.Expr, bound: tuple) -> sp.Expr:
    """The integral of ``expr`` over ``bound`` = (u, a, b), with a and b free of u."""
    u, lower, upper = bound
    by_factor: dict[sp.Expr, list[sp.Expr]] = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        coefficient, factor = term.as_independent(u, as_Add=False)
        by_factor.setdefault(factor, []).append(coefficient)
    return sp.Add(*(sp.Add(*coefficients) * _factor_integral(factor, u, lower, upper)
                    for factor, coefficients in by_factor.items()))


def _factor_integral(factor: sp.Expr, u: sp.Symbol, lower: sp.Expr, upper: sp.Expr) -> sp.Expr:
    power = _power_of(factor, u)
    if power is not None:
        return (upper ** (power + 1) - lower ** (power + 1)) / (power + 1)
    exponents = _trig_exponents(factor, u)
    if exponents is not None:
        value = _over_turns(*exponents, lower, upper)
        if value is not None:
            return value
    return _integrated(factor, u, lower, upper)


def _power_of(factor: sp.Expr, u: sp.Symbol) -> int | None:
    """n when ``factor`` is u**n with n a non-negative integer (1 is u**0)."""
    if factor == 1:
        return 0
    if factor == u:
        return 1
    if factor.is_Pow and factor.base == u and factor.exp.is_Integer and factor.exp >= 0:
        return int(factor.exp)
    return None


def _trig_exponents(factor: sp.Expr, u: sp.Symbol) -> tuple[int, int] | None:
    """(p, q) when ``factor`` is cos(u)**p * sin(u)**q, p, q non-negative integers."""
    p = q = 0
    for part in sp.Mul.make_args(factor):
        base, exponent = part.as_base_exp()
        if not (exponent.is_Integer and exponent >= 0) or base.args != (u,):
            return None
        if isinstance(base, sp.cos):
            p += int(exponent)
        elif isinstance(base, sp.sin):
            q += int(exponent)
        else:
            return None
    return p, q


def _over_turns(p: int, q: int, lower: sp.Expr, upper: sp.Expr) -> sp.Expr | None:
    """∫ cos^p sin^q over a whole turn, [0, pi] or [0, pi/2]; None over other bounds."""
    if sp.expand(upper - lower) == 2 * sp.pi:
        if p % 2 or q % 2:
            return sp.Integer(0)
        return 2 * sp.pi * sp.factorial2(p - 1) * sp.factorial2(q - 1) / sp.factorial2(p + q)
    if lower != 0:
        return None
    if upper == sp.pi / 2:
        return _quarter_turn(p, q)
    if upper == sp.pi:   # cos is odd about pi/2, sin even
        return sp.Integer(0) if p % 2 else 2 * _quarter_turn(p, q)
    return None


def _quarter_turn(p: int, q: int) -> sp.Expr:
    """∫_0^(pi/2) cos^p sin^q = B((p+1)/2, (q+1)/2) / 2, exact (gammas of halves)."""
    half = sp.Rational(1, 2)
    return sp.gamma((p + 1) * half) * sp.gamma((q + 1) * half) / (2 * sp.gamma((p + q) * half + 1))


@lru_cache(maxsize=256)
def _integrated(factor: sp.Expr, u: sp.Symbol, lower: sp.Expr, upper: sp.Expr) -> sp.Expr:
    return sp.integrate(factor, (u, lower, upper))
