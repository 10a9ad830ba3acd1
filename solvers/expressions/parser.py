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
from types import MappingProxyType
from typing import Callable, Mapping

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.lexer import (
    AMP, BEGIN, COMMA, END, EOF, FRAC, FUNC, LBRACE, LBRACK, LPAREN, NAME, NUM, OP, RBRACE,
    RBRACK, ROWSEP, RPAREN, Name, Token, tokenize,
)

__all__ = ["parse_expression", "Limits", "FUNCTIONS", "MAX_NUMBER_BITS"]

FUNCTIONS: Mapping[str, Callable[[sp.Basic], sp.Basic]] = MappingProxyType(
    {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "sqrt": sp.sqrt, "exp": sp.exp})

# Bound on the bits of any exact number sympy is asked to fold (numerator or denominator).
MAX_NUMBER_BITS = 10_000
# The parser recurses five to six Python frames per nesting level; this cap keeps it
# well inside the interpreter's default recursion limit (1000) whatever the caller's depth.
_HARDEST_DEPTH = 120
_UNSUPPORTED_FUNCTIONS = frozenset({
    "ln", "log", "asin", "acos", "atan", "arcsin", "arccos", "arctan", "atan2", "sinh",
    "cosh", "tanh", "sec", "csc", "cot", "abs", "sign", "min", "max"})
_OPENERS = {LPAREN: RPAREN, LBRACK: RBRACK, LBRACE: RBRACE, BEGIN: END}
_CLOSERS = {closer: opener for opener, closer in _OPENERS.items()}
_SHOWN = {LPAREN: "'('", RPAREN: "')'", LBRACK: "'['", RBRACK: "']'", LBRACE: "'{'",
          RBRACE: "'}'", COMMA: "','", AMP: "'&'", ROWSEP: "'\\\\'", FRAC: "'\\frac'",
          BEGIN: "'\\begin'", END: "'\\end'", EOF: "the end", NUM: "a number"}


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
        return _Parser(text, tokens, latex, symbols or {}, new_symbol, limits).parse()
    except RecursionError:
        # Only reachable when the caller is itself nearly out of stack.
        raise ExpressionError("the expression is nested too deeply", text, 0) from None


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


class _Parser:
    """Recursive descent over the token list; one instance per call.

    expression := term (("+" | "-") term)*
    term       := operand (("*" | "/" | juxtaposition) operand)*
    operand    := ("+" | "-")* primary ("^" ("+" | "-")* primary)*   (right-associative)
    primary    := number | name | function | "(" expression ")" | "{" expression "}" | \\frac
    """

    def __init__(self, text: str, tokens: list[Token], latex: bool,
                 symbols: Mapping[str, sp.Basic], new_symbol, limits: Limits):
        self.text = text
        self.tokens = tokens
        self.latex = latex
        self.symbols = symbols
        self.new_symbol = new_symbol
        self.limits = limits
        self.k = 0
        self.pending: list[Token] = []   # letters of a split LaTeX run, served first
        self.depth = 0
        self.nodes = 0
        self.created: dict[str, sp.Basic] = {}

    # -- token stream --------------------------------------------------------------------

    def peek(self) -> Token:
        return self.pending[-1] if self.pending else self.tokens[self.k]

    def advance(self) -> Token:
        if self.pending:
            return self.pending.pop()
        token = self.tokens[self.k]
        self.k += 1
        return token

    def at(self, kind: str, value: object = None) -> bool:
        token = self.peek()
        return token.kind == kind and (value is None or token.value == value)

    def error(self, message: str, position: int | None) -> ExpressionError:
        return ExpressionError(message, self.text, position)

    def unexpected(self, token: Token) -> ExpressionError:
        if token.kind == EOF:
            return self.error("the expression ends too early", token.pos)
        if token.kind == COMMA:
            return self.error("unexpected ',' (a vector is written [a, b, c], as a whole "
                              "answer)", token.pos)
        if token.kind in (AMP, ROWSEP):
            return self.error(f"unexpected {_SHOWN[token.kind]} outside a matrix", token.pos)
        return self.error(f"unexpected {self.shown(token)}", token.pos)

    @staticmethod
    def shown(token: Token) -> str:
        if token.kind == OP:
            return f"'{token.value}'"
        if token.kind == NAME:
            return f"'{token.value.full}'"
        if token.kind == FUNC:
            return f"'{token.value}'"
        return _SHOWN[token.kind]

    def count(self, position: int) -> None:
        self.nodes += 1
        if self.nodes > self.limits.max_terms:
            raise self.error(f"the expression is too large (more than {self.limits.max_terms}"
                             " terms)", position)

    def enter(self, position: int) -> None:
        self.depth += 1
        if self.depth > self.limits.max_depth:
            raise self.error(f"the expression is nested too deeply (more than "
                             f"{self.limits.max_depth} levels)", position)

    def leave(self) -> None:
        self.depth -= 1

    # -- top level -----------------------------------------------------------------------

    def parse(self) -> sp.Basic:
        if self.at(EOF):
            raise self.error("the expression is empty", 0)
        match = self.match_brackets()
        literal = self.matrix_span(match)
        if literal is None:
            result = self.expression()
            if not self.at(EOF):
                raise self.unexpected(self.peek())
            return result
        wrappers, transpose = literal
        for _ in range(wrappers):
            self.enter(self.advance().pos)
        result = self.matrix()
        for _ in range(wrappers):
            self.advance()
        if transpose:
            for _ in range(transpose):
                self.advance()
            result = result.T
        return result

    def match_brackets(self) -> dict[int, tuple[int, bool]]:
        """Pair every opener with its closer, iteratively, before any recursion.

        Returns ``{opener index: (closer index, holds a top-level comma)}``. Raises for
        an unmatched or mismatched bracket and for nesting deeper than ``max_depth``.
        """
        stack: list[list] = []
        pairs: dict[int, tuple[int, bool]] = {}
        for index, token in enumerate(self.tokens):
            if token.kind in _OPENERS:
                stack.append([index, False])
                if len(stack) > self.limits.max_depth:
                    raise self.error(f"the expression is nested too deeply (more than "
                                     f"{self.limits.max_depth} levels)", token.pos)
            elif token.kind in _CLOSERS:
                if not stack:
                    raise self.error(f"unmatched {_SHOWN.get(token.kind, 'end')}", token.pos)
                opener, comma = stack.pop()
                opening = self.tokens[opener]
                if _OPENERS[opening.kind] != token.kind:
                    raise self.error(f"{_SHOWN[token.kind]} does not match "
                                     f"{_SHOWN[opening.kind]} at position {opening.pos + 1}",
                                     token.pos)
                pairs[opener] = (index, comma)
            elif token.kind == COMMA and stack:
                stack[-1][1] = True
        if stack:
            opening = self.tokens[stack[-1][0]]
            raise self.error(f"{_SHOWN[opening.kind]} is never closed", opening.pos)
        return pairs

    def matrix_span(self, pairs: dict[int, tuple[int, bool]]) -> tuple[int, int] | None:
        """If the whole text is one matrix literal, return (wrapping groups, transpose tokens)."""
        tokens = self.tokens
        last = len(tokens) - 2
        transpose = 0
        if last >= 2 and tokens[last - 1].kind == OP and tokens[last - 1].value == "^":
            if tokens[last].kind == NAME and tokens[last].value.full == "T":
                transpose = 2
        if (not transpose and last >= 4 and tokens[last].kind == RBRACE
                and tokens[last - 1].kind == NAME and tokens[last - 1].value.full == "T"
                and tokens[last - 2].kind == LBRACE and tokens[last - 3].kind == OP
                and tokens[last - 3].value == "^"):
            transpose = 4
        for strip in ((transpose, 0) if transpose else (0,)):
            first, end = 0, last - strip
            while first < end and pairs.get(first, (None,))[0] == end:
                kind = tokens[first].kind
                if kind == BEGIN or (kind == LBRACK and (not self.latex or pairs[first][1]
                                                        or tokens[first + 1].kind == LBRACK)):
                    return first, strip
                first, end = first + 1, end - 1
        return None

    def matrix(self) -> sp.ImmutableMatrix:
        start = self.peek()
        rows = self.environment() if start.kind == BEGIN else self.bracket_matrix()
        width = len(rows[0][0])
        for row, position in rows[1:]:
            if len(row) != width:
                raise self.error(f"every row of a matrix needs {width} entries, this one has "
                                 f"{len(row)}", position)
        self.count(start.pos)
        return sp.ImmutableMatrix([row for row, _ in rows])

    def bracket_matrix(self) -> list[tuple[list, int]]:
        """``[a, b, c]`` -> one column; ``[[a, b], [c, d]]`` -> rows."""
        opening = self.advance()
        self.enter(opening.pos)
        if self.at(RBRACK):
            raise self.error("empty vector", opening.pos)
        if not self.at(LBRACK):
            column = [([entry], position) for entry, position in self.entries(RBRACK)]
            self.leave()
            return column
        rows = []
        while True:
            if not self.at(LBRACK):
                raise self.error("a matrix is written [[a, b], [c, d]]: expected '['",
                                 self.peek().pos)
            row_start = self.advance()
            self.enter(row_start.pos)
            if self.at(RBRACK):
                raise self.error("empty matrix row", row_start.pos)
            rows.append(([entry for entry, _ in self.entries(RBRACK)], row_start.pos))
            self.leave()
            if self.at(COMMA):
                self.advance()
                continue
            if not self.at(RBRACK):
                raise self.unexpected(self.peek())
            self.advance()
            self.leave()
            return rows

    def entries(self, closer: str) -> list[tuple[sp.Basic, int]]:
        """Comma-separated entries up to and including ``closer``."""
        found = []
        while True:
            token = self.peek()
            if token.kind == LBRACK:
                raise self.error("a matrix has at most two levels of brackets", token.pos)
            found.append((self.expression(), token.pos))
            if self.at(COMMA):
                self.advance()
                continue
            if not self.at(closer):
                raise self.unexpected(self.peek())
            self.advance()
            return found

    def environment(self) -> list[tuple[list, int]]:
        r"""``\begin{pmatrix} a & b \\ c & d \end{pmatrix}`` -> rows."""
        begin = self.advance()
        self.enter(begin.pos)
        rows: list[tuple[list, int]] = [([], begin.pos)]
        while not self.at(END):
            token = self.peek()
            if token.kind in (AMP, ROWSEP, END):
                raise self.error("empty matrix entry", token.pos)
            rows[-1][0].append(self.expression())
            if self.at(AMP):
                self.advance()
                if self.at(ROWSEP) or self.at(END):
                    raise self.error("empty matrix entry", self.peek().pos)
            elif self.at(ROWSEP):
                self.advance()
                if not self.at(END):
                    rows.append(([], self.peek().pos))
            elif not self.at(END):
                raise self.unexpected(self.peek())
        end = self.advance()
        if end.value != begin.value:
            raise self.error(f"\\end{{{end.value}}} does not match \\begin{{{begin.value}}}",
                             end.pos)
        if not rows[0][0]:
            raise self.error("empty matrix", begin.pos)
        self.leave()
        return rows

    # -- expressions ---------------------------------------------------------------------

    def expression(self) -> sp.Basic:
        first = self.peek()
        terms = [self.term()]
        while self.at(OP, "+") or self.at(OP, "-"):
            sign = self.advance()
            term = self.term()
            terms.append(term if sign.value == "+" else self.negate(term, sign.pos))
        return terms[0] if len(terms) == 1 else self.add(terms, first.pos)

    def term(self) -> sp.Basic:
        first = self.peek()
        factors = [self.operand()]
        divisors: list[sp.Basic] = []
        while True:
            token = self.peek()
            if token.kind == OP and token.value in "*/":
                self.advance()
                factor = self.operand()
                if token.value == "*":
                    factors.append(factor)
                elif factor is sp.S.Zero:
                    raise self.error("division by zero", token.pos)
                else:
                    divisors.append(factor)
            elif token.kind == NUM:
                raise self.error("a number right after an operand needs an explicit '*'",
                                 token.pos)
            elif token.kind in (NAME, FUNC, LPAREN, FRAC, LBRACK, BEGIN) or (
                    self.latex and token.kind == LBRACE):
                factors.append(self.operand())
            else:
                break
        if len(factors) == 1 and not divisors:
            return factors[0]
        return self.multiply(factors, divisors, first.pos)

    def operand(self) -> sp.Basic:
        """Signs, then a primary, then a right-associative chain of powers (no recursion)."""
        first = self.peek()
        negative = self.signs()
        chain = [(self.primary(), False, first.pos)]
        while self.at(OP, "^"):
            caret = self.advance()
            sign = self.signs()
            chain.append((self.primary(), sign, caret.pos))
        value, sign, _ = chain[-1]
        if sign:
            value = self.negate(value, chain[-1][2])
        for index in range(len(chain) - 2, -1, -1):
            base, sign, _ = chain[index]
            value = self.power(base, value, chain[index + 1][2])
            if sign:
                value = self.negate(value, chain[index][2])
        return self.negate(value, first.pos) if negative else value

    def signs(self) -> bool:
        """Consume unary '+'/'-'; True if they make a minus."""
        negative = False
        while self.at(OP, "+") or self.at(OP, "-"):
            negative ^= self.advance().value == "-"
        return negative

    def primary(self) -> sp.Basic:
        token = self.peek()
        kind = token.kind
        if kind == NUM:
            self.advance()
            self.count(token.pos)
            return token.value
        if kind == NAME:
            return self.name()
        if kind == FUNC:
            return self.function()
        if kind in (LPAREN, LBRACE) or (kind == LBRACK and self.latex):
            return self.group()
        if kind == FRAC:
            self.advance()
            numerator = self.group() if self.at(LBRACE) else None
            denominator = self.group() if numerator is not None and self.at(LBRACE) else None
            if denominator is None:
                raise self.error("\\frac needs {numerator}{denominator}", token.pos)
            if denominator is sp.S.Zero:
                raise self.error("division by zero", token.pos)
            return self.multiply([numerator], [denominator], token.pos)
        if kind in (LBRACK, BEGIN):
            raise self.error("a matrix can only be written as a whole: the answer must be "
                             "just the matrix", token.pos)
        raise self.unexpected(token)

    def group(self, function: str | None = None) -> sp.Basic:
        opening = self.advance()
        closer = _OPENERS[opening.kind]
        self.enter(opening.pos)
        if self.at(closer):
            empty = {LPAREN: "parentheses", LBRACK: "brackets", LBRACE: "braces"}
            raise self.error(f"empty {empty[opening.kind]}" if function is None
                             else f"'{function}' needs an argument", opening.pos)
        value = self.expression()
        if not self.at(closer):
            token = self.peek()
            if function is not None and token.kind == COMMA:
                raise self.error(f"'{function}' takes one argument", token.pos)
            if opening.kind == LBRACK and token.kind == COMMA:
                raise self.error("a matrix can only be written as a whole: the answer must "
                                 "be just the matrix", opening.pos)
            raise self.unexpected(token)
        self.advance()
        self.leave()
        return value

    def name(self) -> sp.Basic:
        token = self.advance()
        name: Name = token.value
        if not self.latex and self.at(LPAREN) and not self.peek().space:
            raise self.error(f"unknown function '{name.full}'" + (
                f" (write '{name.full}*(...)' to multiply)" if name.full in self.symbols
                else ""), token.pos)
        self.count(token.pos)
        if name.full == "pi":
            return sp.pi
        if name.full in self.symbols:
            return self.symbols[name.full]
        if name.full in self.created:
            return self.created[name.full]
        if name.letters and all(letter in self.symbols for letter in name.letters[:-1]) \
                and (name.letters[-1] + name.tail) in self.symbols:
            # A LaTeX run like ``mgl`` or ``gc_2``: read the letters one by one, so that a
            # power or subscript binds to the last letter only (``mR^2`` is m*R**2).
            letters = name.letters
            for offset in range(len(letters) - 1, 0, -1):
                piece = letters[offset] + (name.tail if offset == len(letters) - 1 else "")
                self.pending.append(Token(NAME, Name(piece), token.pos + offset, False))
            return self.symbols[letters[0]]
        if name.full in _UNSUPPORTED_FUNCTIONS:
            raise self.error(f"unknown function '{name.full}'", token.pos)
        squeezed = _squeezed(name.full)
        if squeezed != name.full and squeezed in self.symbols:
            return self.symbols[squeezed]  # a textbook subscript written plainly: m_2 is m2
        if self.new_symbol is not None:
            symbol = self.created[name.full] = self.new_symbol(name.full)
            return symbol
        raise self.error(f"unknown symbol '{name.full}'" + _suggestion(name.full, self.symbols),
                         token.pos)

    def function(self) -> sp.Basic:
        token = self.advance()
        name = token.value
        exponent = caret = index = None
        if self.latex and self.at(OP, "^"):
            # \sin^2 x is sin(x)**2
            caret = self.advance()
            negative = self.signs()
            exponent = self.primary()
            if negative:
                exponent = self.negate(exponent, caret.pos)
            if exponent == -1:
                raise self.error(f"inverse functions are not supported ('\\{name}^{{-1}}')",
                                 caret.pos)
        if self.latex and name == "sqrt" and self.at(LBRACK):
            index = self.group()
            if index is sp.S.Zero:
                raise self.error("a root of index 0 is undefined", token.pos)
        opening = self.peek()
        if opening.kind == LPAREN or (self.latex and opening.kind == LBRACE):
            argument = self.group(function=name)
        elif self.latex and opening.kind not in (EOF, OP, RPAREN, RBRACE, RBRACK, COMMA, AMP,
                                                 ROWSEP, END):
            self.enter(opening.pos)
            argument = self.operand()
            if opening.kind == NUM and self.peek().kind in (NAME, LPAREN, LBRACE):
                # \cos 2\theta is cos(2*theta); \sin x y stays sin(x)*y
                argument = self.multiply([argument, self.operand()], [], opening.pos)
            self.leave()
        else:
            raise self.error(f"'{name}' needs its argument in parentheses: {name}(x)",
                             opening.pos)
        self.count(token.pos)
        if index is not None:
            value = self.power(argument, self.multiply([sp.S.One], [index], token.pos),
                               token.pos)
        else:
            value = FUNCTIONS[name](argument)
        self.check_defined(value, token.pos)
        if exponent is not None:
            value = self.power(value, exponent, caret.pos)
        return value

    # -- building sympy nodes, with their cost bounded first -----------------------------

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
            if base is sp.S.Zero and exponent.is_negative:
                raise self.error("division by zero (0 to a negative power)", position)
            n, d = _coefficient_size(base)
            self.check_size(max(n, d) * int(sp.ceiling(abs(exponent))), position)
        self.count(position)
        value = sp.Pow(base, exponent)
        self.check_defined(value, position)
        return value


def _squeezed(name: str) -> str:
    """``m_1`` -> ``m1``, ``theta_2_dot`` -> ``theta2_dot``: underscores dropped, the
    derivative suffix kept."""
    stem, dot, suffix = name.rpartition("_d")
    core, ending = (stem, dot + suffix) if dot and suffix in ("ot", "dot") else (name, "")
    return core.replace("_", "") + ending


def _suggestion(name: str, symbols: Mapping[str, sp.Basic]) -> str:
    """A hint for an unknown name: ``m_1`` -> m1, ``m3g`` -> m3*g (when those are known)."""
    if not symbols:
        return ""
    squeezed = _squeezed(name)
    if squeezed != name and squeezed in symbols:
        return f" (did you mean '{squeezed}'?)"
    if len(name) <= 40:
        # split[i]: a way to write name[:i] as known names, found left to right
        split: list[list[str] | None] = [[]] + [None] * len(name)
        for end in range(1, len(name) + 1):
            for begin in range(end):
                if split[begin] is not None and name[begin:end] in symbols:
                    split[end] = split[begin] + [name[begin:end]]
                    break
        if split[-1] is not None and len(split[-1]) > 1:
            return f" (did you mean '{'*'.join(split[-1])}'?)"
    return ""
