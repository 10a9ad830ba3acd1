"""Plain Python numbers as sympy objects, without ever calling ``sympify`` on text.

>>> as_sympy(3), as_sympy(0.5)
(3, 0.500000000000000)
>>> out_of_range(sympy.Integer(10)**41 * sympy.Symbol("m")), out_of_range(sympy.Rational(1, 2))
(100000000000000000000000000000000000000000, None)
>>> as_sympy("__import__('os')")
Traceback (most recent call last):
    ...
TypeError: as_sympy takes sympy objects and numbers, not str
"""

from __future__ import annotations

import numbers

import sympy
import sympy as sp

__all__ = ["as_sympy", "MAX_MAGNITUDE", "out_of_range"]

#: the largest magnitude of a number an exercise file may write (a body value in SI units):
#: a body's largest result, an inertia rho*L^5 (six factors), stays below 1e240, and even in
#: mg*mm^2 (a factor 1e12) far inside a double's range (1.8e308)
MAX_MAGNITUDE = sp.Integer(10) ** 40


def as_sympy(value) -> sp.Basic:
    """``value`` if it is a sympy object; an exact Integer/Rational or a Float for a number."""
    if isinstance(value, sp.Basic):
        return value
    if isinstance(value, bool) or not isinstance(value, numbers.Number):
        raise TypeError(f"as_sympy takes sympy objects and numbers, not {type(value).__name__}")
    if isinstance(value, numbers.Integral):
        return sp.Integer(int(value))
    if isinstance(value, numbers.Rational):
        return sp.Rational(value.numerator, value.denominator)
    return sp.Float(float(value))


def out_of_range(value: sp.Basic) -> sp.Basic | None:
    """The first number in ``value`` that is not finite or larger than :data:`MAX_MAGNITUDE`
    in magnitude, or None when every number is within range."""
    if value.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        return next(a for a in (sp.zoo, sp.nan, sp.oo, -sp.oo) if value.has(a))
    for number in sorted(value.atoms(sp.Number), key=abs, reverse=True):
        if abs(number) > MAX_MAGNITUDE:
            return number
        break
    return None
