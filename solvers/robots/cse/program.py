"""Straight-line symbolic programs: temporaries named as they are made, 3-vector algebra.

In: sympy expressions built one small step at a time (the Newton-Euler recursion).
Out: a :class:`Program` -- an ordered list of assignments ``(temp, expr)`` in which every
expression is small (its operands are numbers, input symbols or earlier temporaries), plus
:class:`CSEBlock`, the assignments a set of outputs needs, in order.

Naming during the recursion is what keeps the expressions from blowing up (SymPyBotics and
SYMORO do the same); an expression met again gets its old name, so common subexpressions
are shared without a separate elimination pass. Exact numbers stay exact, so the zeros of
a numeric DH table (cos(pi/2), a = 0, a zero mass) prune whole terms.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import sympy as sp

from robodyn.solvers.expressions.numbers import as_sympy
from robodyn.solvers.robots.cse.canonical import negative, product, total

__all__ = ["Program", "CSEBlock", "Vec", "ZERO3", "times", "plus", "minus", "add", "sub", "scale",
           "cross", "matvec",
           "matTvec", "cross_z", "count_operations", "floated", "symbols_read"]

Vec = tuple  # three sympy expressions
ZERO3: Vec = (sp.S.Zero, sp.S.Zero, sp.S.Zero)


@dataclass(frozen=True)
class CSEBlock:
    """``outputs`` (a matrix in the temporaries) after running ``assignments`` in order."""

    assignments: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: sp.ImmutableMatrix

    def expanded(self) -> sp.ImmutableMatrix:
        """The outputs with every temporary substituted back (big: for tests only)."""
        values: dict[sp.Symbol, sp.Expr] = {}
        for temp, expr in self.assignments:
            values[temp] = expr.xreplace(values)
        return self.outputs.xreplace(values)

    def symbols_read(self) -> set[sp.Symbol]:
        """Every symbol the assignments and outputs read (temporaries included)."""
        return symbols_read(self.assignments, self.outputs)

    def operations(self) -> int:
        """Arithmetic operations of assignments + outputs, numbers as floats (sympy count_ops)."""
        return count_operations([e for _, e in self.assignments] + list(self.outputs))


def symbols_read(assignments: Iterable[tuple[sp.Symbol, sp.Expr]],
                 outputs: sp.MatrixBase) -> set[sp.Symbol]:
    """The symbols that the right-hand sides of ``assignments`` and ``outputs`` read.

    >>> a, b, t = sp.symbols('a b t')
    >>> sorted(symbols_read([(t, a + 1)], sp.Matrix([t * b])), key=str)
    [a, b, t]
    """
    read: set[sp.Symbol] = set()
    for _, expr in assignments:
        read |= expr.free_symbols
    return read | outputs.free_symbols


def _is_trivial(expr: sp.Expr) -> bool:
    """Numbers, symbols and -symbol are written inline: a name would not save anything."""
    if expr.is_Atom:
        return True
    if expr.is_number and not expr.has(sp.Symbol):
        return True   # exact constants such as sqrt(2) or cos(3/10) stay exact and inline
    args = expr.args
    return expr.is_Mul and len(args) == 2 and args[0] is sp.S.NegativeOne and args[1].is_Symbol


def _negative(expr: sp.Expr) -> bool:
    """A product with a negative coefficient, or a sum of such terms only."""
    if expr.is_Mul:
        coefficient = expr.args[0]
        return coefficient.is_Number and coefficient < 0
    if expr.is_Add:
        return all((term < 0) if term.is_Number else _negative(term) for term in expr.args)
    return False


class Program:
    """An ordered list of assignments; :meth:`name` adds one (or reuses an equal one)."""

    def __init__(self, prefix: str = "x"):
        self.prefix = prefix
        self.assignments: list[tuple[sp.Symbol, sp.Expr]] = []
        self._names: dict[sp.Expr, sp.Symbol] = {}
        self._temps: set[sp.Symbol] = set()

    def name(self, expr: sp.Expr) -> sp.Expr:
        """A temporary standing for ``expr``, or ``expr`` itself when it is trivial."""
        expr = as_sympy(expr)
        if _is_trivial(expr):
            return expr
        if _negative(expr):
            # Name the positive form: -t is then free where it is used (a subtraction),
            # where naming -2*a or -a - b would cost a negation of its own.
            return negative(self.name(negative(expr)))
        known = self._names.get(expr)
        if known is not None:
            return known
        temp = sp.Symbol(f"{self.prefix}{len(self.assignments)}", real=True)
        self.assignments.append((temp, expr))
        self._names[expr] = temp
        self._temps.add(temp)
        return temp

    def vec(self, v: Iterable[sp.Expr]) -> Vec:
        return tuple(self.name(e) for e in v)

    def is_temp(self, symbol: sp.Basic) -> bool:
        return symbol in self._temps

    def block(self, outputs: sp.MatrixBase) -> CSEBlock:
        """The assignments ``outputs`` depends on, in program order."""
        needed: set[sp.Symbol] = set()
        stack = [s for e in outputs for s in e.free_symbols if s in self._temps]
        index = {temp: k for k, (temp, _) in enumerate(self.assignments)}
        while stack:
            temp = stack.pop()
            if temp in needed:
                continue
            needed.add(temp)
            stack.extend(s for s in self.assignments[index[temp]][1].free_symbols
                         if s in self._temps and s not in needed)
        kept = tuple(pair for pair in self.assignments if pair[0] in needed)
        return CSEBlock(kept, sp.ImmutableMatrix(outputs))


# -- 3-vectors as tuples (much cheaper than sympy matrices for small, sparse work) -------------
# Exact zeros and ones are sympy singletons: skipping them by identity saves most of the
# sympy arithmetic of a numeric DH table (half the entries of R and p are 0 or ±1).
_ZERO, _ONE = sp.S.Zero, sp.S.One


def _mul(a: sp.Expr, b: sp.Expr) -> sp.Expr:
    a, b = _exact(a), _exact(b)
    if a is _ZERO or b is _ZERO:
        return _ZERO
    if a is _ONE:
        return b
    if b is _ONE:
        return a
    return product(a, b)


def _exact(value) -> sp.Expr:
    """A Python number given to a vector helper (``scale(3, u)``) as a sympy number."""
    return value if isinstance(value, sp.Basic) else as_sympy(value)


def _sum(terms) -> sp.Expr:
    terms = [t for t in map(_exact, terms) if t is not _ZERO]
    if not terms:
        return _ZERO
    return terms[0] if len(terms) == 1 else total(terms)


def times(a: sp.Expr, b: sp.Expr) -> sp.Expr:
    """a · b, built as sympy would but without its flatten (zeros and ones skipped)."""
    return _mul(a, b)


def plus(*terms: sp.Expr) -> sp.Expr:
    """The sum of ``terms``, built as sympy would but without its flatten."""
    return _sum(terms)


def minus(a: sp.Expr) -> sp.Expr:
    """-a, built as sympy would."""
    return negative(_exact(a))


def add(*vectors: Vec) -> Vec:
    return tuple(_sum(parts) for parts in zip(*vectors))


def sub(u: Vec, v: Vec) -> Vec:
    return tuple(_sum((u[i], negative(v[i]))) for i in range(3))


def scale(k: sp.Expr, v: Vec) -> Vec:
    return (_mul(k, v[0]), _mul(k, v[1]), _mul(k, v[2]))


def cross(u: Vec, v: Vec) -> Vec:
    return (_sum((_mul(u[1], v[2]), negative(_mul(u[2], v[1])))),
            _sum((_mul(u[2], v[0]), negative(_mul(u[0], v[2])))),
            _sum((_mul(u[0], v[1]), negative(_mul(u[1], v[0])))))


def cross_z(u: Vec) -> Vec:
    """u × z for z = (0, 0, 1)."""
    return (u[1], negative(u[0]), _ZERO)


def matvec(R: Sequence[Sequence[sp.Expr]], v: Vec) -> Vec:
    return tuple(_sum(_mul(R[i][j], v[j]) for j in range(3)) for i in range(3))


def matTvec(R: Sequence[Sequence[sp.Expr]], v: Vec) -> Vec:
    return tuple(_sum(_mul(R[j][i], v[j]) for j in range(3)) for i in range(3))


# -- counting and printing -----------------------------------------------------------------
def floated(expr: sp.Expr, digits: int = 17) -> sp.Expr:
    """``expr`` with every constant that is not an integer turned into a Float."""
    if expr.is_Integer or expr.is_Symbol:
        return expr
    if expr.is_number:
        return sp.Float(expr.evalf(digits), digits)
    if not expr.args:
        return expr
    if expr.is_Pow and expr.exp.is_Integer:
        return sp.Pow(floated(expr.base, digits), expr.exp)
    return expr.func(*(floated(a, digits) for a in expr.args))


def count_operations(exprs: Iterable[sp.Expr]) -> int:
    """sympy ``count_ops`` summed over ``exprs``, constants counted as the floats they print as."""
    return sum(sp.count_ops(floated(e)) for e in exprs)
