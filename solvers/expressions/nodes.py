"""Building sympy nodes with their cost bounded first (a mixin of the grammar's parser).

sympy folds exact numbers as it builds ``Add``, ``Mul`` and ``Pow``; before asking it to,
each builder estimates the bits of the numbers it would fold from the operands'
coefficients and refuses past :data:`MAX_NUMBER_BITS` (``9**9**9**9`` fails at once
instead of running out of memory). Every node built counts towards ``Limits.max_terms``.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["NodeBuilder", "MAX_NUMBER_BITS"]

# Bound on the bits of any exact number sympy is asked to fold (numerator or denominator).
MAX_NUMBER_BITS = 10_000


def _coefficient_size(expr: sp.Basic) -> tuple[int, int]:
    """Bits of the numerator and denominator of the number sympy would fold out of ``expr``."""
    if expr.is_Rational:
        return abs(expr.p).bit_length(), expr.q.bit_length() - 1
    if expr.is_Mul and expr.args[0].is_Rational:
        return _coefficient_size(expr.args[0])
    if expr.is_Add:
        sizes = [_coefficient_size(arg) for arg in expr.args if arg.is_Rational or arg.is_Mul]
        return (max((n for n, _ in sizes), default=0), max((d for _, d in sizes), default=0))
    if expr.is_Pow and expr.base.is_Rational:
        return _coefficient_size(expr.base)
    return 0, 0


class NodeBuilder:
    """``negate``, ``add``, ``multiply``, ``power`` for :class:`~.grammar.Parser`."""

    def check_defined(self, value: sp.Basic, position: int) -> None:
        if value is sp.zoo or value is sp.nan or value is sp.oo or value is -sp.oo:
            raise self.error("the expression is undefined here (division by zero)", position)

    def check_size(self, bits: int, position: int) -> None:
        if bits > MAX_NUMBER_BITS:
            raise self.error("the numbers in the expression are too large", position)

    def negate(self, value: sp.Basic, position: int) -> sp.Basic:
        self.count(position)
        return sp.Mul(sp.S.NegativeOne, value)

    def add(self, terms: list[sp.Basic], position: int) -> sp.Basic:
        # Folding k rationals costs at most the product of their distinct denominators.
        numerator_bits, denominators = 0, set()
        for term in terms:
            for part in (term.args if term.is_Add else (term,)):
                coefficient = part if part.is_Rational else (
                    part.args[0] if part.is_Mul and part.args[0].is_Rational else None)
                if coefficient is not None:
                    numerator_bits = max(numerator_bits, abs(coefficient.p).bit_length())
                    denominators.add(coefficient.q)
        denominator_bits = sum(q.bit_length() - 1 for q in denominators)
        self.check_size(numerator_bits + denominator_bits + len(terms).bit_length(), position)
        self.count(position)
        return sp.Add(*terms)

    def multiply(self, factors: list[sp.Basic], divisors: list[sp.Basic],
                 position: int) -> sp.Basic:
        numerator_bits = denominator_bits = 0
        for factor in factors:
            n, d = _coefficient_size(factor)
            numerator_bits, denominator_bits = numerator_bits + n, denominator_bits + d
        for divisor in divisors:
            n, d = _coefficient_size(divisor)
            numerator_bits, denominator_bits = numerator_bits + d, denominator_bits + n
        self.check_size(max(numerator_bits, denominator_bits), position)
        self.count(position)
        value = sp.Mul(*factors, *(sp.Pow(divisor, sp.S.NegativeOne) for divisor in divisors))
        self.check_defined(value, position)
        return value

    def power(self, base: sp.Basic, exponent: sp.Basic, position: int) -> sp.Basic:
        if exponent.is_Number:
            if abs(exponent) > self.limits.max_exponent:
                raise self.error(f"the exponent {exponent} is larger than "
                                 f"{self.limits.max_exponent}", position)
            inner = max((abs(factor.exp) for factor in (base.args if base.is_Mul else (base,))
                         if factor.is_Pow and factor.exp.is_Number), default=sp.S.One)
            if abs(exponent) * inner > self.limits.max_exponent:   # sympy folds (x^a)^b to x^(a*b)
                raise self.error(f"the combined exponent {abs(exponent) * inner} of nested powers "
                                 f"is larger than {self.limits.max_exponent}", position)
            if base is sp.S.Zero and exponent.is_negative:
                raise self.error("division by zero (0 to a negative power)", position)
            n, d = _coefficient_size(base)
            self.check_size(max(n, d) * int(sp.ceiling(abs(exponent))), position)
        self.count(position)
        value = sp.Pow(base, exponent)
        self.check_defined(value, position)
        return value

