"""Text -> tokens for :mod:`robodyn.solvers.expressions.parser`.

In: a formula as typed by a teacher or a student, either in plain syntax
(``2*m3*g*cos(theta2)``) or in LaTeX (``2 m_3 g \\cos\\theta_2``). Out: one list of
:class:`Token`, the same small language for both syntaxes, ending with an ``EOF`` token.
LaTeX is lexed *into* the plain language: ``\\cdot`` is ``*``, ``\\left(`` is ``(``,
``m_{3}`` is the name ``m3``, ``\\dot{\\theta}_2`` is the name ``theta2_dot``, the
arguments of ``\\frac`` and ``\\sqrt`` always come out wrapped in braces.

Nothing here evaluates anything; number literals become exact sympy Rationals, with
their size bounded before any big integer is built. Every token carries the 0-based
offset of its first character in the *original* text, even after Unicode spellings
(``θ``, ``π``, ``·``, ``−``, ``²``) have been mapped to ASCII.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import NamedTuple

import sympy as sp

from robodyn.solvers.errors import ExpressionError

__all__ = ["Token", "Name", "tokenize", "is_latex", "GREEK", "MAX_NUMBER_DIGITS"]

# A literal may spell at most this many decimal digits once its exponent is applied
# (``1e999999`` would otherwise build a million-digit integer before anything is checked).
MAX_NUMBER_DIGITS = 1000

# Token kinds. Values: NUM -> sympy Rational, NAME -> Name, FUNC -> function name,
# OP -> one of "+-*/^", BEGIN/END -> environment name; the others carry None.
NUM, NAME, FUNC, OP, FRAC = "NUM", "NAME", "FUNC", "OP", "FRAC"
LPAREN, RPAREN, LBRACK, RBRACK, LBRACE, RBRACE = "(", ")", "[", "]", "{", "}"
COMMA, AMP, ROWSEP, BEGIN, END, EOF = ",", "&", "\\\\", "BEGIN", "END", "EOF"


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


@dataclass
class _Awaiting:
    """A \\frac or \\sqrt still waiting for TeX arguments at brace depth ``depth``."""

    depth: int
    left: int            # arguments still to come
    at: int              # offset of the command, for errors
    sqrt: bool
    in_index: bool = False   # inside \\sqrt's optional [index]


FUNCTION_NAMES = frozenset({"sin", "cos", "tan", "sqrt", "exp"})

GREEK = {
    "alpha": "alpha", "beta": "beta", "gamma": "gamma", "delta": "delta",
    "epsilon": "epsilon", "varepsilon": "epsilon", "zeta": "zeta", "eta": "eta",
    "theta": "theta", "vartheta": "theta", "iota": "iota", "kappa": "kappa",
    "lambda": "lambda", "mu": "mu", "nu": "nu", "xi": "xi", "rho": "rho", "varrho": "rho",
    "sigma": "sigma", "tau": "tau", "upsilon": "upsilon", "phi": "phi", "varphi": "phi",
    "chi": "chi", "psi": "psi", "omega": "omega", "Gamma": "Gamma", "Delta": "Delta",
    "Theta": "Theta", "Lambda": "Lambda", "Xi": "Xi", "Sigma": "Sigma", "Phi": "Phi",
    "Psi": "Psi", "Omega": "Omega", "pi": "pi",
}

_UNICODE_GREEK = {
    "α": "alpha", "β": "beta", "γ": "gamma", "δ": "delta", "ε": "epsilon", "ζ": "zeta",
    "η": "eta", "θ": "theta", "ϑ": "theta", "ι": "iota", "κ": "kappa", "λ": "lambda",
    "μ": "mu", "ν": "nu", "ξ": "xi", "ρ": "rho", "σ": "sigma", "τ": "tau", "φ": "phi",
    "ϕ": "phi", "χ": "chi", "ψ": "psi", "ω": "omega", "π": "pi", "Θ": "Theta",
    "Φ": "Phi", "Ψ": "Psi", "Ω": "Omega", "Δ": "Delta", "Γ": "Gamma", "Λ": "Lambda",
    "Σ": "Sigma",
}
_UNICODE_OPERATORS = {"·": "*", "⋅": "*", "×": "*", "∗": "*", "−": "-", "–": "-", "÷": "/"}
_SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789"))
_SUBSCRIPTS = dict(zip("₀₁₂₃₄₅₆₇₈₉", "0123456789"))
_UNICODE_SPACES = frozenset("\u00a0\u2002\u2003\u2004\u2005\u2006\u2007\u2008\u2009\u200a\u202f\u205f\u3000")

_NUMBER = re.compile(r"(?:[0-9]+(?:\.[0-9]+)?|\.[0-9]+)(?:[eE]([+-]?[0-9]+))?")
_PLAIN_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_LETTERS = re.compile(r"[A-Za-z]+")
_LATEX_RUN = re.compile(r"[A-Za-z][A-Za-z0-9]*")
_DOT_SUFFIX = re.compile(r"_(ddot|dot)(?![A-Za-z0-9])")
_SPACE = frozenset(" \t\r\n\f\v")
_DIGITS = frozenset("0123456789")
_ENVIRONMENT = re.compile(r"\{\s*([A-Za-z*]+)\s*\}")

_MATRIX_ENVIRONMENTS = frozenset({"matrix", "pmatrix", "bmatrix", "Bmatrix", "smallmatrix"})
_SPACING_COMMANDS = frozenset({"quad", "qquad", "displaystyle", "textstyle"})
_SIZE_COMMANDS = frozenset(f"{size}{side}" for size in ("big", "Big", "bigg", "Bigg")
                           for side in ("", "l", "r", "m"))
_TIMES_COMMANDS = frozenset({"cdot", "times", "ast"})
_FRAC_COMMANDS = frozenset({"frac", "dfrac", "tfrac"})


def _starts_number(s: str, i: int) -> bool:
    return s[i] in _DIGITS or (s[i] == "." and s[i + 1:i + 2] in _DIGITS)


def is_latex(text: str) -> bool:
    """True when ``text`` is written in LaTeX (has a backslash, a brace or a ``$``)."""
    return any(mark in text for mark in ("\\", "{", "$"))


def tokenize(text: str) -> tuple[list[Token], bool]:
    """Split ``text`` into tokens; returns ``(tokens, latex)``. Raises ExpressionError."""
    latex = is_latex(text)
    normal, origin = _normalize(text, latex)
    lexer = _LatexLexer(text, normal, origin) if latex else _PlainLexer(text, normal, origin)
    return lexer.run(), latex


def _normalize(text: str, latex: bool) -> tuple[str, list[int]]:
    """Map Unicode spellings to ASCII; ``origin[k]`` is the original offset of character k."""
    if text.isascii():
        return text, list(range(len(text) + 1))
    pieces: list[str] = []
    origin: list[int] = []
    for index, char in enumerate(text):
        if char in _UNICODE_GREEK:
            name = _UNICODE_GREEK[char]
            piece = f"\\{name} " if latex else name
        elif char in _UNICODE_OPERATORS:
            piece = _UNICODE_OPERATORS[char]
        elif char in _SUPERSCRIPTS or char == "⁻":
            # x²³ is x^23 and x⁻¹ is x^-1: only the first superscript opens the exponent
            piece = _SUPERSCRIPTS.get(char, "-")
            if index == 0 or not (text[index - 1] in _SUPERSCRIPTS or text[index - 1] == "⁻"):
                piece = "^" + piece
        elif char in _SUBSCRIPTS:
            piece = "_" + _SUBSCRIPTS[char] if latex else _SUBSCRIPTS[char]
        elif char in _UNICODE_SPACES:
            piece = " "
        else:
            piece = char
        pieces.append(piece)
        origin.extend([index] * len(piece))
    origin.append(len(text))
    return "".join(pieces), origin


class _Lexer:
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
        while self.i < len(s) and s[self.i] in _SPACE:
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


class _PlainLexer(_Lexer):
    """``2*m3*g*cos(theta2) + theta2_dot**2``: identifiers, numbers, operators, brackets."""

    def run(self) -> list[Token]:
        s = self.s
        while True:
            self.skip_space()
            if self.i >= len(s):
                break
            char = s[self.i]
            if _starts_number(s, self.i):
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


class _LatexLexer(_Lexer):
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
        elif _starts_number(s, i):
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
        while j < len(self.s) and self.s[j] in _SPACE:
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
