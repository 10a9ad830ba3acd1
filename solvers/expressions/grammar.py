"""The recursive-descent grammar of robodyn's expressions: tokens -> sympy.

One :class:`Parser` per call of :func:`~robodyn.solvers.expressions.parser.parse_expression`.
The grammar is here; matrix literals (:mod:`.matrices`), names (:mod:`.names`) and the
bounded building of sympy nodes (:mod:`.nodes`) are its mixins.
"""

from __future__ import annotations

from types import MappingProxyType
from typing import Callable, Mapping

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.matrices import MatrixRules
from robodyn.solvers.expressions.names import NameRules
from robodyn.solvers.expressions.nodes import NodeBuilder
from robodyn.solvers.expressions.tokens import (
    AMP, BEGIN, COMMA, END, EOF, FRAC, FUNC, LBRACE, LBRACK, LPAREN, NAME, NUM, OP, OPENERS,
    RBRACE, RBRACK, ROWSEP, RPAREN, SHOWN, Token,
)

__all__ = ["Parser", "FUNCTIONS"]

FUNCTIONS: Mapping[str, Callable[[sp.Basic], sp.Basic]] = MappingProxyType(
    {"sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "sqrt": sp.sqrt, "exp": sp.exp,
     "sign": sp.sign, "sgn": sp.sign})   # sign / sgn: Coulomb friction's sgn(q̇)


class Parser(MatrixRules, NameRules, NodeBuilder):
    """Recursive descent over the token list; one instance per call.

    expression := term (("+" | "-") term)*
    term       := operand (("*" | "/" | juxtaposition) operand)*
    operand    := ("+" | "-")* primary ("^" ("+" | "-")* primary)*   (right-associative)
    primary    := number | name | function | "(" expression ")" | "{" expression "}" | \\frac
    """

    def __init__(self, text: str, tokens: list[Token], latex: bool,
                 symbols: Mapping[str, sp.Basic], new_symbol, limits):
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
            return self.error(f"unexpected {SHOWN[token.kind]} outside a matrix", token.pos)
        return self.error(f"unexpected {self.shown(token)}", token.pos)

    @staticmethod
    def shown(token: Token) -> str:
        if token.kind == OP:
            return f"'{token.value}'"
        if token.kind == NAME:
            return f"'{token.value.full}'"
        if token.kind == FUNC:
            return f"'{token.value}'"
        return SHOWN[token.kind]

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
        closer = OPENERS[opening.kind]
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
