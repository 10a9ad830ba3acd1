"""robodyn's own safe expression parser: text -> sympy object, never ``eval``.

In: a formula from an exercise file (any identifier becomes a new symbol through
``new_symbol``) or an untrusted student answer (only the exercise's symbols), in plain
syntax or LaTeX (see :mod:`robodyn.solvers.expressions.lexer` and the "Answer files"
contract in docs/answers.md). Out: a sympy ``Expr``, or an ``ImmutableMatrix`` for a vector
(``[a, b, c]`` is 3x1) or a matrix (``[[1, 0], [0, 1]]``, ``\\begin{pmatrix}...``).

The tree is built node by node with sympy constructors (``Add``, ``Mul``, ``Pow``,
``Rational``, ``sin``...). Everything that could make that expensive is bounded before
sympy sees it: length, nesting depth, number of nodes, numeric exponents, and the size of
the exact numbers sympy folds together (``9**9**9**9`` fails at once instead of running
out of memory). Choices worth knowing:

- A matrix is only ever a whole answer (possibly wrapped in parentheses, possibly
  followed by ``^T``); ``2*[a, b]`` is the error "a matrix can only be written as a whole".
- Juxtaposition multiplies at the precedence of ``*``: ``a/2b`` is ``(a/2)*b``. A number
  right after an operand (``x 2``, ``(a)3``) is an error: write ``*``.
- In plain syntax ``name(`` without a space is a call, so ``m(a+b)`` is "unknown function
  'm'" while ``m (a+b)`` multiplies; in LaTeX ``m(a+b)`` multiplies.
- In LaTeX ``\\sin x`` takes the next operand (``\\sin x^2`` is ``sin(x**2)``, ``\\sin x y``
  is ``sin(x)*y``), a number and the operand after it (``\\cos 2\\theta`` is
  ``cos(2*theta)``); ``\\sin^2 x`` is ``sin(x)**2``. Brackets group unless they hold a
  top-level vector.
- ``pi`` is the constant; ``e``, ``E`` and ``I`` are ordinary symbols.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.grammar import FUNCTIONS, Parser
from robodyn.solvers.expressions.lexer import tokenize
from robodyn.solvers.expressions.nodes import MAX_NUMBER_BITS

__all__ = ["parse_expression", "Limits", "FUNCTIONS", "MAX_NUMBER_BITS"]

# The parser recurses five to six Python frames per nesting level; this cap keeps it
# well inside the interpreter's default recursion limit (1000) whatever the caller's depth.
_HARDEST_DEPTH = 120


@dataclass(frozen=True)
class Limits:
    """What one expression may cost; beyond any bound it is an ExpressionError."""

    max_length: int = 10_000      # characters
    max_depth: int = 100          # nesting of parentheses/brackets/braces/function calls
    max_exponent: int = 100       # |numeric exponent| allowed in ^ or **
    max_terms: int = 2_000        # nodes of the resulting tree, counted while building

    def __post_init__(self):
        for field in ("max_length", "max_depth", "max_exponent", "max_terms"):
            value = getattr(self, field)
            if not isinstance(value, int) or value < 1:
                raise ValueError(f"Limits.{field} must be a positive integer, not {value!r}")
        if self.max_depth > _HARDEST_DEPTH:
            raise ValueError(f"Limits.max_depth may be at most {_HARDEST_DEPTH}")


def parse_expression(text: str, symbols: Mapping[str, sp.Symbol] | None = None, *,
                     new_symbol: Callable[[str], sp.Symbol] | None = None,
                     limits: Limits = Limits()) -> sp.Basic:
    """Parse ``text`` into a sympy Expr, or an ImmutableMatrix for [..] vectors/matrices.

    Known names come from ``symbols`` (name -> Symbol). An unknown identifier calls
    ``new_symbol(name)`` if given (exercise files), otherwise raises ExpressionError
    ("unknown symbol 'm3g'") with the position of the identifier. Anything unreadable
    raises ``ExpressionError(message, text, position)``, position 0-based.

    >>> m, g = sp.symbols("m g")
    >>> parse_expression("2 m g*0.15", {"m": m, "g": g})
    3*g*m/10
    >>> parse_expression(r"\\frac{1}{2} m_{1}", new_symbol=sp.Symbol)
    m1/2
    """
    if not isinstance(text, str):
        raise ExpressionError(f"an expression must be text, not {type(text).__name__}",
                              "", None)
    if len(text) > limits.max_length:
        raise ExpressionError(f"the expression is longer than {limits.max_length} characters",
                              text, limits.max_length)
    tokens, latex = tokenize(text)
    try:
        return Parser(text, tokens, latex, symbols or {}, new_symbol, limits).parse()
    except RecursionError:
        # Only reachable when the caller is itself nearly out of stack.
        raise ExpressionError("the expression is nested too deeply", text, 0) from None
