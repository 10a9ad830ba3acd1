"""Display-only sympy nodes for the substituted forms of a Step.

Solvers build a substituted form such as ``R^T omega + theta_dot z`` without evaluating it,
so the renderer can show the actual matrices as the source document does. sympy's own
``MatMul(..., evaluate=False)``, ``MatAdd(..., evaluate=False)``, ``Transpose`` and
``Integral`` cover products, sums, transposes and integrals; this module adds what sympy
lacks. The printer in :mod:`robodyn.templates.notation` knows how to print these nodes.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["CrossProduct", "OrderedMatAdd", "Degrees", "times", "plus", "cross"]


class CrossProduct(sp.MatrixExpr):
    """The cross product ``a × b`` of two 3-vectors (or display nodes), left unevaluated."""

    def __new__(cls, a: sp.Basic, b: sp.Basic):
        return sp.Basic.__new__(cls, a, b)

    @property
    def shape(self):
        return (3, 1)

    @property
    def left(self) -> sp.Basic:
        return self.args[0]

    @property
    def right(self) -> sp.Basic:
        return self.args[1]

    def doit(self, **hints):
        a = _evaluate(self.left, **hints)
        b = _evaluate(self.right, **hints)
        return sp.ImmutableMatrix(a).cross(sp.ImmutableMatrix(b))


def _evaluate(node: sp.Basic, **hints) -> sp.Basic:
    return node.doit(**hints) if hasattr(node, "doit") else node


def times(*factors: sp.Basic) -> sp.Basic:
    """An unevaluated product of matrices/scalars: ``times(R.T, omega)`` shows ``R^T ω``."""
    return sp.MatMul(*factors, evaluate=False)


class OrderedMatAdd(sp.MatAdd):
    """A sum of matrix terms that keeps the order it was written in (``MatAdd`` sorts)."""

    def __new__(cls, *terms: sp.Basic):
        return sp.Basic.__new__(cls, *terms)

    def doit(self, **hints):
        terms = [term.doit(**hints) if hasattr(term, "doit") else term for term in self.args]
        total = terms[0].as_explicit() if hasattr(terms[0], "as_explicit") else terms[0]
        for term in terms[1:]:
            total = total + (term.as_explicit() if hasattr(term, "as_explicit") else term)
        return sp.ImmutableMatrix(total)


def plus(*terms: sp.Basic) -> sp.Basic:
    """An unevaluated sum of matrix-valued terms, shown term by term in the order given."""
    return OrderedMatAdd(*terms)


def cross(a: sp.Basic, b: sp.Basic) -> "CrossProduct":
    """An unevaluated cross product ``a × b``."""
    return CrossProduct(a, b)


class Degrees(sp.Basic):
    """An angle shown in degrees (``-90°``), as the DH tables of the source write them."""

    def __new__(cls, value: sp.Basic):
        return sp.Basic.__new__(cls, value)

    @property
    def value(self) -> sp.Basic:
        return self.args[0]
