"""LaTeX math -> the plain token language (see :mod:`robodyn.solvers.expressions.lexer`).

``\\cdot`` is ``*``, ``\\left(`` is ``(``, ``m_{3}`` is the name ``m3``, ``\\dot{\\theta}_2``
is the name ``theta2_dot``, the arguments of ``\\frac`` and ``\\sqrt`` always come out
wrapped in braces; a command outside the small supported set is an error that names it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.greek import PARSER_NAMES as GREEK
from robodyn.solvers.expressions.tokens import (
    AMP, BEGIN, END, EOF, FRAC, FUNC, FUNCTION_NAMES, LBRACE, NAME, NUM, OP, RBRACE, ROWSEP,
    SPACE, BaseLexer, Name, Token, starts_number,
)

__all__ = ["LatexLexer"]


@dataclass
class _Awaiting:
    """A \\frac or \\sqrt still waiting for TeX arguments at brace depth ``depth``."""

    depth: int
    left: int            # arguments still to come
    at: int              # offset of the command, for errors
    sqrt: bool
    in_index: bool = False   # inside \\sqrt's optional [index]


_LETTERS = re.compile(r"[A-Za-z]+")
_LATEX_RUN = re.compile(r"[A-Za-z][A-Za-z0-9]*")
_DOT_SUFFIX = re.compile(r"_(ddot|dot)(?![A-Za-z0-9])")
_ENVIRONMENT = re.compile(r"\{\s*([A-Za-z*]+)\s*\}")

_MATRIX_ENVIRONMENTS = frozenset({"matrix", "pmatrix", "bmatrix", "Bmatrix", "smallmatrix"})
_SPACING_COMMANDS = frozenset({"quad", "qquad", "displaystyle", "textstyle"})
_SIZE_COMMANDS = frozenset(f"{size}{side}" for size in ("big", "Big", "bigg", "Bigg")
                           for side in ("", "l", "r", "m"))
_TIMES_COMMANDS = frozenset({"cdot", "times", "ast"})
_FRAC_COMMANDS = frozenset({"frac", "dfrac", "tfrac"})


class LatexLexer(BaseLexer):
    """LaTeX math, lexed into the plain token language (see the module docstring)."""

    def __init__(self, text: str, normal: str, origin: list[int]):
        super().__init__(text, normal, origin)
        self.braces: list[int] = []   # offsets of the '{' still open
        self.pending: list[_Awaiting] = []

    def run(self) -> list[Token]:
        s = self.s
        while True:
            self.skip_space()
            if self.i >= len(s):
                break
            if self.pending and self.pending[-1].depth == len(self.braces):
                if self.argument():
                    continue
            self.token()
        if self.braces:
            raise self.fail("'{' is never closed", self.braces[-1])
        if self.pending:
            raise self.missing_argument(self.pending[-1])
        self.emit(EOF, None, len(s))
        return self.out

    def argument(self) -> bool:
        """Handle the next TeX argument of a pending \\frac or \\sqrt; True if consumed."""
        entry = self.pending[-1]
        s, i = self.s, self.i
        char = s[i]
        if entry.in_index:
            entry.in_index = char != "]"
            return False
        if char == "{":
            entry.left -= 1
            if entry.left == 0:
                self.pending.pop()
            return False
        if entry.sqrt and char == "[":
            entry.in_index = True
            return False
        if entry.sqrt and char == "(":
            self.pending.pop()   # \sqrt(x), as a function call
            return False
        # A TeX argument without braces is one character or one command: \frac12, \frac\pi2
        self.emit(LBRACE, None, i)
        if char.isascii() and char.isdigit():
            self.emit(NUM, sp.Integer(int(char)), i)
            self.i += 1
        elif char.isascii() and char.isalpha():
            self.emit(NAME, Name(char), i)
            self.i += 1
        elif char == "\\":
            self.command()
        else:
            raise self.missing_argument(entry)
        self.emit(RBRACE, None, i)
        entry.left -= 1
        if entry.left == 0:
            self.pending.remove(entry)
        return True

    def missing_argument(self, entry: _Awaiting) -> ExpressionError:
        if entry.sqrt:
            return self.fail("'\\sqrt' needs its argument: \\sqrt{x}", entry.at)
        return self.fail("a fraction is written \\frac{numerator}{denominator}", entry.at)

    def token(self) -> None:
        s, i = self.s, self.i
        char = s[i]
        if char == "\\":
            self.command()
        elif starts_number(s, i):
            self.number()
        elif char.isascii() and char.isalpha():
            self.letter_run()
        elif char == "^":
            self.emit(OP, "^", i)
            self.i += 1
            self.skip_space()
            # TeX: a superscript without braces is one letter (x^ab is x^a b)
            if self.i < len(s) and s[self.i].isascii() and s[self.i].isalpha():
                self.emit(NAME, Name(s[self.i]), self.i)
                self.i += 1
        elif char == "{":
            self.braces.append(i)
            self.emit(LBRACE, None, i)
            self.i += 1
        elif char == "}":
            if not self.braces:
                raise self.fail("unmatched '}'")
            self.braces.pop()
            self.emit(RBRACE, None, i)
            self.i += 1
        elif char == "&":
            self.emit(AMP, None, i)
            self.i += 1
        elif char in "~$":
            self.space = True
            self.i += 1
        elif not self.operator():
            raise self.unexpected()

    def letter_run(self) -> None:
        start = self.i
        run = _LATEX_RUN.match(self.s, start).group(0)
        self.i = start + len(run)
        if run in FUNCTION_NAMES:
            self.emit(FUNC, run, start)
            return
        tail = self.name_tail()
        if run.isalpha() and len(run) > 1:
            self.emit(NAME, Name(run + tail, run, tail), start)
        else:
            self.emit(NAME, Name(run + tail), start)

    def name_tail(self) -> str:
        """Read what follows a name: a subscript ``_k``/``_{...}`` and/or ``_dot``/``_ddot``."""
        space = self.space
        tail = ""
        while True:
            match = _DOT_SUFFIX.match(self.s, self.i)
            if match:
                self.i = match.end()
                tail += "_" + match.group(1)
                break
            if tail:
                break
            tail = self.optional_subscript()
            if not tail:
                break
        self.space = space
        return tail

    def optional_subscript(self) -> str:
        """A subscript if one follows (TeX allows spaces before ``_``), else ``""``."""
        j = self.i
        while j < len(self.s) and self.s[j] in SPACE:
            j += 1
        if not self.s.startswith("_", j):
            return ""
        self.i = j
        return self.subscript()

    def subscript(self) -> str:
        """At ``_``: return the subscript flattened to letters and digits (``{x_3}`` -> ``x3``)."""
        s = self.s
        underscore = self.i
        self.i += 1
        self.skip_space()
        if self.i >= len(s):
            raise self.fail("a subscript is missing after '_'", underscore)
        char = s[self.i]
        if char.isascii() and char.isalnum():
            self.i += 1
            return char
        if char == "\\":
            return self.greek_name()
        if char != "{":
            raise self.fail("a subscript is missing after '_'", underscore)
        opened = self.i
        depth = 0
        parts: list[str] = []
        while True:
            if self.i >= len(s):
                raise self.fail("'{' is never closed", opened)
            char = s[self.i]
            if char == "{":
                depth += 1
            elif char == "}":
                depth -= 1
                if depth == 0:
                    self.i += 1
                    break
            elif char == "\\":
                parts.append(self.greek_name())
                continue
            elif char.isascii() and char.isalnum():
                parts.append(char)
            elif char not in "_ ":
                raise self.fail(f"unexpected character {char!r} in a subscript")
            self.i += 1
        if not parts:
            raise self.fail("empty subscript", underscore)
        return "".join(parts)

    def greek_name(self) -> str:
        """At a backslash: read a Greek letter command and return its name."""
        start = self.i
        match = _LETTERS.match(self.s, start + 1)
        word = match.group(0) if match else ""
        if word not in GREEK:
            raise self.fail(f"expected a letter or a Greek letter, not '\\{word}'", start)
        self.i = match.end()
        return GREEK[word]

    def command(self) -> None:
        s = self.s
        start = self.i
        match = _LETTERS.match(s, start + 1)
        if not match:
            nxt = s[start + 1:start + 2]
            self.i = start + 2
            if nxt == "\\":
                self.emit(ROWSEP, None, start)
            elif nxt in (",", ";", ":", "!", " ", "[", "]", "(", ")"):
                # thin spaces, and the display-math delimiters \[ \] \( \) of a pasted formula
                self.space = True
            elif not nxt:
                raise self.fail("a lone '\\' ends the expression", start)
            else:
                raise self.fail(f"unsupported LaTeX command '\\{nxt}'", start)
            return
        word = match.group(0)
        self.i = match.end()
        if word in _SPACING_COMMANDS or word in _SIZE_COMMANDS:
            self.space = True
        elif word in _TIMES_COMMANDS:
            self.emit(OP, "*", start)
        elif word == "div":
            self.emit(OP, "/", start)
        elif word in _FRAC_COMMANDS or word == "sqrt":
            sqrt = word == "sqrt"
            self.emit(FUNC if sqrt else FRAC, "sqrt" if sqrt else None, start)
            self.pending.append(_Awaiting(len(self.braces), 1 if sqrt else 2, start, sqrt))
        elif word in FUNCTION_NAMES:
            self.emit(FUNC, word, start)
        elif word in GREEK:
            self.emit(NAME, Name(GREEK[word] + self.name_tail()), start)
        elif word in ("dot", "ddot"):
            self.dotted(word, start)
        elif word in ("left", "right"):
            self.delimiter(word, start)
        elif word in ("begin", "end"):
            self.environment(word, start)
        elif word in ("top", "intercal"):
            self.emit(NAME, Name("T"), start)
        else:
            raise self.fail(f"unsupported LaTeX command '\\{word}'", start)

    def dotted(self, word: str, start: int) -> None:
        r"""``\dot{X}_k``, ``\dot{X_k}``, ``\dot X_k`` -> the name ``Xk_dot`` (``_ddot``)."""
        s = self.s
        space = self.space
        self.skip_space()
        if self.i >= len(s):
            raise self.fail(f"'\\{word}' needs a letter", start)
        if s[self.i] == "{":
            opened = self.i
            self.i += 1
            self.skip_space()
            base = self.dotted_base(word, start)
            inner = self.optional_subscript()
            self.skip_space()
            if not s.startswith("}", self.i):
                raise self.fail(f"'\\{word}{{...}}' holds one name; '}}' expected", opened)
            self.i += 1
        else:
            base = self.dotted_base(word, start, single=True)
            inner = ""
        outer = self.optional_subscript()
        if inner and outer:
            raise self.fail("a name has two subscripts", start)
        self.space = space
        self.emit(NAME, Name(f"{base}{inner or outer}_{word}"), start)

    def dotted_base(self, word: str, start: int, single: bool = False) -> str:
        s = self.s
        if self.i < len(s) and s[self.i] == "\\":
            return self.greek_name()
        match = _LATEX_RUN.match(s, self.i)
        if not match:
            raise self.fail(f"'\\{word}' needs a letter", start)
        end = self.i + 1 if single else match.end()
        base = s[self.i:end]
        self.i = end
        return base

    def delimiter(self, word: str, start: int) -> None:
        self.skip_space()
        char = self.s[self.i:self.i + 1]
        opening, closing = word == "left", word == "right"
        if (opening and char in ("(", "[")) or (closing and char in (")", "]")):
            self.emit(char, None, start)
            self.i += 1
        elif char in ("|", "\\"):
            raise self.fail(f"'\\{word}{char}' is not supported (no absolute values or "
                            "braces as delimiters)", start)
        else:
            raise self.fail(f"'\\{word}' must be followed by a parenthesis or a bracket", start)

    def environment(self, word: str, start: int) -> None:
        s = self.s
        self.skip_space()
        match = _ENVIRONMENT.match(s, self.i)
        if not match:
            raise self.fail(f"'\\{word}' needs an environment name in braces", start)
        name = match.group(1)
        if name not in _MATRIX_ENVIRONMENTS:
            raise self.fail(f"the environment '{name}' is not supported (use pmatrix or "
                            "bmatrix)", start)
        self.i = match.end()
        self.emit(BEGIN if word == "begin" else END, name, start)
