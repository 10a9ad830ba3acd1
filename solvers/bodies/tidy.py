"""The form a body's results are written in: factored as a teacher writes them.

``tidy`` factors an expression, then undoes what ``factor`` does that no textbook does:

- a difference of squares split into two factors is joined again:
  ``-pi*h*rho*(a - b)*(a + b)`` -> ``pi*h*rho*(b**2 - a**2)``;
- a sum with more negative than positive terms is negated (the sign goes in front), and a
  leading minus in front of a sum is taken into a sum where it leaves no more negative
  terms than positive ones (``-m*(a - b)`` -> ``m*(b - a)``), in a numerator or a
  denominator alike;
- sines and cosines of one angle are simplified first (``c**2*cos(phi)**2 + c**2*sin(phi)**2``
  is ``c**2``).

>>> import sympy as sp
>>> a, b, h, rho = sp.symbols("a b h rho", positive=True)
>>> tidy(-sp.pi * h * rho * (a - b) * (a + b))
pi*h*rho*(-a**2 + b**2)
>>> m_r, m_t = sp.symbols("m_r m_t", positive=True)
>>> tidy(a * m_t / (-4 * m_r - 4 * m_t + 4 * a * b * rho - 4 * sp.pi * h))
-a*m_t/(4*(-a*b*rho + pi*h + m_r + m_t))
>>> phi, c = sp.symbols("phi c", positive=True)
>>> tidy(c**2 * sp.cos(phi)**2 + c**2 * sp.sin(phi)**2)
c**2
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.core.mul import _keep_coeff

from robodyn.solvers.expressions.numbers import as_sympy

__all__ = ["tidy"]


def tidy(expr: sp.Expr) -> sp.Expr:
    """``expr`` factored, with differences of squares joined and no minus before a sum."""
    return _tidied(as_sympy(expr))   # a solver's value (sympy or a plain number), never text


@lru_cache(maxsize=1024)
def _tidied(expr: sp.Expr) -> sp.Expr:
    """tidy of one expression, remembered: a composite body tidies the same entries again
    (a symmetric tensor's mirror entries, each part's tensor in the sum and in its step)."""
    if any(f.free_symbols for f in expr.atoms(sp.sin, sp.cos)):   # of an angle symbol
        expr = sp.trigsimp(expr)
    expr = sp.factor(expr)
    numerator, denominator = sp.fraction(expr)
    (c_top, top, top_sign), (c_bottom, bottom, bottom_sign) = _joined(numerator), _joined(denominator)
    sign = top_sign * bottom_sign
    if sign < 0:
        top, sign = _absorbed(top)
    return _keep_coeff(sign * c_top / c_bottom, sp.Mul(*top) / sp.Mul(*bottom))


def _absorbed(factors: list) -> tuple[list, int]:
    """The factors of -product with the minus taken into a sum of it that stays balanced."""
    for k, factor in enumerate(factors):
        if factor.is_Add and not _more_negative(-factor):
            return factors[:k] + [sp.expand(-factor)] + factors[k + 1:], 1
    return factors, -1


def _more_negative(total: sp.Expr) -> bool:
    terms = sp.Add.make_args(total)
    return sum(1 for t in terms if t.could_extract_minus_sign()) > len(terms) / 2


def _joined(product: sp.Expr) -> tuple[sp.Expr, list, int]:
    """(positive number, the other factors, sign) of a product, with differences of squares
    joined and every sum made mostly positive."""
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
    coefficient, sign = sp.Integer(1), 1
    rest = []
    for factor in factors:
        if factor.is_Add:   # 4*x + 4*y -> 4*(x + y)
            content, factor = factor.primitive()
            coefficient *= content
        if factor.is_Number:
            coefficient *= factor
        elif factor.is_Add and _more_negative(factor):
            rest.append(sp.expand(-factor))
            sign = -sign
        else:
            rest.append(factor)
    if coefficient.is_negative:
        coefficient, sign = -coefficient, -sign
    return coefficient, rest, sign
