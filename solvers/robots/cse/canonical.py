"""Products and sums of monomials built straight in sympy's canonical form.

In: sympy expressions of the shapes the Newton-Euler program makes -- exact Rationals,
symbols (temporaries, joint variables, parameters), functions such as cos(θ), their
powers, and products of these with an optional Rational coefficient ("monomials").
Out: the very objects ``a * b`` and ``Add(*terms)`` would return (equal args in equal
order, so equal hashes: a program's name lookup finds them), without running sympy's
general ``flatten``, which is most of the time of a big robot's model.

How: a monomial is (coefficient, factors): ``3*x*y`` is (3, (x, y)), ``x`` is (1, (x,)).
A product of monomials with no base in common multiplies the coefficients and merges the
factors in sympy's order (``Basic.compare``, as ``Mul.flatten`` sorts them); a sum
collects equal factor tuples, adds their coefficients and sorts the terms as
``Add.flatten`` does, constant first. Anything else -- a sum inside a product (sympy
distributes a number over it), a shared base (x * x*y is x²y), a number that is not
Rational (sqrt(2) combines with other numbers) -- is left to sympy, so the result is
always exactly sympy's. ``tests/robots/cse/test_canonical.py`` checks that.
"""

from __future__ import annotations

from typing import Sequence

import sympy as sp
from sympy.core.basic import _args_sortkey

__all__ = ["negative", "product", "total"]

_ONE, _ZERO, _MINUS_ONE = sp.S.One, sp.S.Zero, sp.S.NegativeOne
_Mul, _Add = sp.Mul, sp.Add


def _monomial(expr: sp.Expr):
    """(coefficient, factors) of a plain monomial, or None when sympy must decide."""
    if expr.is_Mul:
        args = expr.args
        head = args[0]
        if head.is_Rational:
            coefficient, factors = head, args[1:]
        elif head.is_number:
            return None
        else:
            coefficient, factors = _ONE, args
        for factor in factors:
            if factor.is_Add or factor.is_number:
                return None
        return coefficient, factors
    if expr.is_Add or expr.is_number:
        return None
    return _ONE, (expr,)


def _build(coefficient: sp.Expr, factors: Sequence[sp.Expr]) -> sp.Expr:
    """The monomial ``coefficient * factors`` (factors already in sympy's order)."""
    if coefficient is _ONE:
        return factors[0] if len(factors) == 1 else _Mul._from_args(tuple(factors), True)
    return _Mul._from_args((coefficient, *factors), True)


def _base(factor: sp.Expr) -> sp.Expr:
    return factor.base if factor.is_Pow else factor


def product(a: sp.Expr, b: sp.Expr) -> sp.Expr:
    """``a * b`` for two non-zero operands (neither is sympy's One)."""
    if a.is_Rational:
        if b.is_Rational:
            return a * b
        a, b = b, a
    if b.is_Rational:   # a monomial times a number: scale the coefficient
        split = _monomial(a)
        if split is None:
            return a * b
        coefficient = split[0] * b
        return _build(coefficient, split[1]) if coefficient is not _ZERO else _ZERO
    split_a, split_b = _monomial(a), _monomial(b)
    if split_a is None or split_b is None:
        return a * b
    bases_a = {_base(f) for f in split_a[1]}
    if any(_base(f) in bases_a for f in split_b[1]):
        return a * b   # x * x*y: sympy combines the powers
    factors = sorted(split_a[1] + split_b[1], key=_args_sortkey)
    return _build(split_a[0] * split_b[0], factors)


def total(terms: Sequence[sp.Expr]) -> sp.Expr:
    """``Add(*terms)`` for two or more terms."""
    constant = _ZERO
    collected: dict[tuple, sp.Expr] = {}
    flat = []
    for term in terms:   # a sum among the terms is flattened into them, as sympy does
        if term.is_Add:
            flat.extend(term.args)
        else:
            flat.append(term)
    for term in flat:
        if term.is_Rational:
            constant += term
            continue
        split = _monomial(term)
        if split is None:
            return _Add(*terms)
        coefficient, factors = split
        known = collected.get(factors)
        collected[factors] = coefficient if known is None else known + coefficient
    kept = [_build(c, factors) for factors, c in collected.items() if c is not _ZERO]
    if len(kept) > 1:
        kept.sort(key=_args_sortkey)
    if constant is not _ZERO:
        kept.insert(0, constant)
    if not kept:
        return _ZERO
    return kept[0] if len(kept) == 1 else _Add._from_args(tuple(kept), True)


def negative(a: sp.Expr) -> sp.Expr:
    """``-a``: sympy distributes the sign over a sum's terms."""
    if a.is_Add:
        return total([negative(term) for term in a.args])
    return product(_MINUS_ONE, a) if a is not _ZERO else _ZERO
