"""Plain Python numbers as sympy objects, without ever calling ``sympify`` on text.

>>> as_sympy(3), as_sympy(0.5)
(3, 0.500000000000000)
>>> as_sympy("__import__('os')")
Traceback (most recent call last):
    ...
TypeError: as_sympy takes sympy objects and numbers, not str
"""

from __future__ import annotations

import numbers

import sympy as sp

__all__ = ["as_sympy"]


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
