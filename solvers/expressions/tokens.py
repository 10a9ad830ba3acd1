"""The token language shared by both lexers, and their common machinery.

A :class:`Token` carries its kind, its value and the 0-based offset of its first
character in the *original* text. :class:`BaseLexer` holds the normalized text, a cursor,
the tokens emitted so far, and reads numbers, operators and punctuation the same way for
plain syntax and LaTeX. Number literals become exact sympy Rationals, with their size
bounded before any big integer is built.
"""

from __future__ import annotations

import re
from typing import NamedTuple

import sympy as sp

from robodyn.solvers.errors import ExpressionError

__all__ = ["Token", "Name", "BaseLexer", "MAX_NUMBER_DIGITS", "FUNCTION_NAMES", "starts_number",
           "NUM", "NAME", "FUNC", "OP", "FRAC", "LPAREN", "RPAREN", "LBRACK", "RBRACK",
           "LBRACE", "RBRACE", "COMMA", "AMP", "ROWSEP", "BEGIN", "END", "EOF", "SPACE",
           "OPENERS", "CLOSERS", "SHOWN"]


# A literal may spell at most this many decimal digits once its exponent is applied
# (``1e999999`` would otherwise build a million-digit integer before anything is checked).
MAX_NUMBER_DIGITS = 1000

# Token kinds. Values: NUM -> sympy Rational, NAME -> Name, FUNC -> function name,
# OP -> one of "+-*/^", BEGIN/END -> environment name; the others carry None.
NUM, NAME, FUNC, OP, FRAC = "NUM", "NAME", "FUNC", "OP", "FRAC"
LPAREN, RPAREN, LBRACK, RBRACK, LBRACE, RBRACE = "(", ")", "[", "]", "{", "}"
COMMA, AMP, ROWSEP, BEGIN, END, EOF = ",", "&", "\\\\", "BEGIN", "END", "EOF"
# The brackets that pair up, and how an error message names a token kind.
OPENERS = {LPAREN: RPAREN, LBRACK: RBRACK, LBRACE: RBRACE, BEGIN: END}
CLOSERS = {closer: opener for opener, closer in OPENERS.items()}
SHOWN = {LPAREN: "'('", RPAREN: "')'", LBRACK: "'['", RBRACK: "']'", LBRACE: "'{'",
          RBRACE: "'}'", COMMA: "','", AMP: "'&'", ROWSEP: "'\\\\'", FRAC: "'\\frac'",
          BEGIN: "'\\begin'", END: "'\\end'", EOF: "the end", NUM: "a number"}


class Name(NamedTuple):
    """A name as written. ``letters`` is set only for a LaTeX run of two or more letters,
    which the parser may read as a product of one-letter symbols; ``tail`` (subscript and
    ``_dot``/``_ddot`` suffix) then belongs to the run's last letter."""

    full: str
    letters: str = ""
    tail: str = ""


class Token(NamedTuple):
    kind: str
    value: object
    pos: int      # offset in the original text
    space: bool   # whitespace right before it (plain ``m (a+b)`` multiplies, ``m(a+b)`` calls)


FUNCTION_NAMES = frozenset({"sin", "cos", "tan", "sqrt", "exp", "sign", "sgn"})

_NUMBER = re.compile(r"(?:[0-9]+(?:\.[0-9]+)?|\.[0-9]+)(?:[eE]([+-]?[0-9]+))?")
SPACE = frozenset(" \t\r\n\f\v")
_DIGITS = frozenset("0123456789")


def starts_number(s: str, i: int) -> bool:
    return s[i] in _DIGITS or (s[i] == "." and s[i + 1:i + 2] in _DIGITS)


class BaseLexer:
    """Shared machinery: the normalized text, a cursor, emitted tokens, located errors."""

    def __init__(self, text: str, normal: str, origin: list[int]):
        self.text = text
        self.s = normal
        self.origin = origin
        self.i = 0
        self.out: list[Token] = []
        self.space = False

    def fail(self, message: str, at: int | None = None) -> ExpressionError:
        at = self.i if at is None else at
        return ExpressionError(message, self.text, self.origin[min(at, len(self.s))])

    def emit(self, kind: str, value: object, at: int) -> None:
        self.out.append(Token(kind, value, self.origin[at], self.space))
        self.space = False

    def skip_space(self) -> None:
        s = self.s
        while self.i < len(s) and s[self.i] in SPACE:
            self.i += 1
            self.space = True

    def number(self) -> None:
        """Read a decimal literal at the cursor as its exact value (``0.15`` -> 3/20)."""
        start = self.i
        match = _NUMBER.match(self.s, start)
        literal = match.group(0)
        end = match.end()
        if literal == "0" and end + 1 < len(self.s) and self.s[end] in "xXbBoO" \
                and self.s[end + 1].isalnum():
            raise self.fail("hexadecimal, octal and binary numbers are not supported", start)
        mantissa, _, _ = literal.partition("e") if "e" in literal else literal.partition("E")
        whole, _, fraction = mantissa.partition(".")
        exponent_text = match.group(1) or "0"
        digits = (whole + fraction).lstrip("0")
        if len(exponent_text.lstrip("+-")) > 6:
            raise self.fail(f"the number {literal!r} is too large", start)
        exponent = int(exponent_text) - len(fraction)
        if digits and len(digits) + abs(exponent) > MAX_NUMBER_DIGITS:
            raise self.fail(f"the number {literal!r} has too many digits", start)
        if not digits:
            value = sp.S.Zero
        elif exponent >= 0:
            value = sp.Integer(int(digits) * 10 ** exponent)
        else:
            value = sp.Rational(int(digits), 10 ** -exponent)
        self.emit(NUM, value, start)
        self.i = end

    def unexpected(self) -> ExpressionError:
        char = self.s[self.i]
        hints = {"=": "write only the expression, without '='", ".": "decimals need a digit "
                 "on both sides of '.', and '.' does nothing else", "'": "quotes are not "
                 "allowed", '"': "quotes are not allowed", "_": "'_' must follow a name"}
        message = f"unexpected character {char!r}"
        if char in hints:
            message += f" ({hints[char]})"
        return self.fail(message)

    def operator(self) -> bool:
        """Emit an operator or punctuation token at the cursor; False if there is none."""
        s, i = self.s, self.i
        char = s[i]
        if char == "*" and s.startswith("**", i):
            self.emit(OP, "^", i)
            self.i += 2
        elif char in "+-*/^":
            self.emit(OP, char, i)
            self.i += 1
        elif char in "()[],":
            self.emit(char, None, i)
            self.i += 1
        else:
            return False
        return True

