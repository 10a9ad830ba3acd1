"""Text -> tokens for :mod:`robodyn.solvers.expressions.parser`.

In: a formula as typed by a teacher or a student, either in plain syntax
(``2*m3*g*cos(theta2)``) or in LaTeX (``2 m_3 g \\cos\\theta_2``). Out: one list of
:class:`Token`, the same small language for both syntaxes, ending with an ``EOF`` token.
LaTeX is lexed *into* the plain language: ``\\cdot`` is ``*``, ``\\left(`` is ``(``,
``m_{3}`` is the name ``m3``, ``\\dot{\\theta}_2`` is the name ``theta2_dot``, the
arguments of ``\\frac`` and ``\\sqrt`` always come out wrapped in braces.

The pieces: :mod:`.unicode_input` maps Unicode spellings to ASCII, :mod:`.tokens` holds
the token kinds and what both lexers share (numbers, operators), :mod:`.latex_lexer` reads
LaTeX; plain syntax is read here. Nothing evaluates anything. Every token carries the 0-based
offset of its first character in the *original* text, even after Unicode spellings
(``θ``, ``π``, ``·``, ``−``, ``²``) have been mapped to ASCII.
"""

from __future__ import annotations

import re

from robodyn.solvers.expressions.greek import PARSER_NAMES as GREEK
from robodyn.solvers.expressions.latex_lexer import LatexLexer
from robodyn.solvers.expressions.tokens import (
    EOF, FUNC, FUNCTION_NAMES, MAX_NUMBER_DIGITS, NAME, BaseLexer, Name, Token, starts_number,
)
from robodyn.solvers.expressions.unicode_input import normalize

__all__ = ["Token", "Name", "tokenize", "is_latex", "GREEK", "MAX_NUMBER_DIGITS"]

_PLAIN_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def is_latex(text: str) -> bool:
    """True when ``text`` is written in LaTeX (has a backslash, a brace or a ``$``)."""
    return any(mark in text for mark in ("\\", "{", "$"))


def tokenize(text: str) -> tuple[list[Token], bool]:
    """Split ``text`` into tokens; returns ``(tokens, latex)``. Raises ExpressionError."""
    latex = is_latex(text)
    normal, origin = normalize(text, latex)
    lexer = LatexLexer(text, normal, origin) if latex else _PlainLexer(text, normal, origin)
    return lexer.run(), latex


class _PlainLexer(BaseLexer):
    """``2*m3*g*cos(theta2) + theta2_dot**2``: identifiers, numbers, operators, brackets."""

    def run(self) -> list[Token]:
        s = self.s
        while True:
            self.skip_space()
            if self.i >= len(s):
                break
            char = s[self.i]
            if starts_number(s, self.i):
                self.number()
            elif char.isascii() and (char.isalpha() or char == "_"):
                match = _PLAIN_NAME.match(s, self.i)
                word = match.group(0)
                kind = FUNC if word in FUNCTION_NAMES else NAME
                self.emit(kind, word if kind == FUNC else Name(word), self.i)
                self.i = match.end()
            elif not self.operator():
                raise self.unexpected()
        self.emit(EOF, None, len(s))
        return self.out

