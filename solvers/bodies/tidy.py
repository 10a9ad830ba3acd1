"""The form a body's results are written in: factored as a teacher writes them.

``tidy`` factors an expression, then undoes what ``factor`` does that no textbook does:

- a difference of squares split into two factors is joined again:
  ``-pi*h*rho*(a - b)*(a + b)`` -> ``pi*h*rho*(b**2 - a**2)``;
- a leading minus in front of a sum is taken into the sum (``-m*(a - b)`` -> ``m*(b - a)``);
- sines and cosines of one angle are simplified first (``c**2*cos(phi)**2 + c**2*sin(phi)**2``
  is ``c**2``).

>>> import sympy as sp
>>> a, b, h, rho = sp.symbols("a b h rho", positive=True)
>>> tidy(-sp.pi * h * rho * (a - b) * (a + b))
pi*h*rho*(-a**2 + b**2)
>>> phi, c = sp.symbols("phi c", positive=True)
>>> tidy(c**2 * sp.cos(phi)**2 + c**2 * sp.sin(phi)**2)
c**2
"""

from __future__ import annotations

import sympy as sp

__all__ = ["tidy"]


def tidy(expr: sp.Expr) -> sp.Expr:
    """``expr`` factored, with differences of squares joined and no minus before a sum."""
    expr = sp.sympify(expr)
    if expr.has(sp.sin, sp.cos):
        expr = sp.trigsimp(expr)
    expr = sp.factor(expr)
    numerator, denominator = sp.fraction(expr)
    return _joined(numerator) / _joined(denominator)


def _joined(product: sp.Expr) -> sp.Expr:
    factors = list(sp.Mul.make_args(product))
    sums = [f for f in factors if f.is_Add and len(f.args) == 2]
    for i, first in enumerate(sums):
        for second in sums[i + 1:]:
            joined = sp.expand(first * second)
            if first in factors and second in factors and joined.is_Add and len(joined.args) == 2:
                factors.remove(first)
                factors.remove(second)
                factors.append(joined)
                break
    coefficient = sp.Integer(1)
    rest = []
    for factor in factors:
        if factor.is_Number:
            coefficient *= factor
        else:
            rest.append(factor)
    if coefficient.is_negative:
        for k, factor in enumerate(rest):
            if factor.is_Add:
                rest[k], coefficient = sp.expand(-factor), -coefficient
                break
    return sp.Mul(coefficient, *rest)
