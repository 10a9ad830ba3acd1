"""Trigonometric polynomials: the one exact zero test and the sin² reduction.

In: sympy expressions polynomial in sines and cosines of angles (sums of independent
symbols, as joint variables are), with any other factors. Out:

- :func:`canonical`: expand angle sums into single angles and reduce modulo
  sin² + cos² = 1 (sine degree at most 1); the monomials left are independent, so
- :func:`vanishes` is exact: ``canonical(expr) == 0``;
- :func:`reduce_sin_squares`: sin(x)^n written with cos(x)^2 = 1 - sin(x)^2 (n >= 2), the
  form in which diagnoses compare terms without spurious s² + c² pairs.

>>> from sympy import symbols, sin, cos
>>> a, b = symbols("a b", real=True)
>>> vanishes(sin(a + b) - sin(a)*cos(b) - cos(a)*sin(b))
True
>>> vanishes(sin(a)**2 + cos(a)**2)
False
>>> vanishes(sin(a)**2 + cos(a)**2 - 1)
True
"""

from __future__ import annotations

import sympy as sp

__all__ = ["canonical", "vanishes", "reduce_sin_squares"]


def canonical(expr: sp.Expr) -> sp.Expr:
    """Trig sums expanded into single angles, reduced modulo sin² + cos² = 1 (sin degree ≤ 1)."""
    expr = sp.expand(sp.expand_trig(sp.expand(expr)))
    args = sorted({a.args[0] for a in expr.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    if not args:
        return expr
    sines = {x: sp.Dummy(f"s_{i}") for i, x in enumerate(args)}
    cosines = {x: sp.Dummy(f"c_{i}") for i, x in enumerate(args)}
    replacements = {sp.sin(x): sines[x] for x in args}
    replacements.update({sp.cos(x): cosines[x] for x in args})
    expr = sp.expand(expr.xreplace(replacements))
    reduced = []
    for term in sp.Add.make_args(expr):
        powers = term.as_powers_dict()
        factor = term
        for x, s in sines.items():
            e = powers.get(s, 0)
            if e >= 2:
                factor = factor / s ** (e - e % 2) * (1 - cosines[x] ** 2) ** (e // 2)
        reduced.append(factor)
    return sp.expand(sp.Add(*reduced))


def vanishes(expr: sp.Expr) -> bool:
    """True when ``expr`` is identically zero as a trig polynomial of independent angles.

    Exact: after expanding angle sums, the monomials with sin degree ≤ 1 are independent.
    (Angles must be independent symbols, as joint variables are; constant angles have
    already evaluated to numbers.)
    """
    return canonical(expr) == 0


def reduce_sin_squares(expr: sp.Expr) -> sp.Expr:
    """Write sin(x)^n (n >= 2) with cos(x)^2 = 1 - sin(x)^2 so identities cancel."""
    def is_square(e):
        return e.is_Pow and isinstance(e.base, sp.sin) and e.exp.is_Integer and e.exp >= 2

    for _ in range(60):
        reduced = sp.expand(expr.replace(is_square, lambda e: (1 - sp.cos(e.base.args[0]) ** 2)
                                         * e.base ** (e.exp - 2)))
        if reduced == expr:
            return reduced
        expr = reduced
    return expr
