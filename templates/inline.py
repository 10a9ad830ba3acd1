r"""Inline text for every format: prose with ``$...$`` math -> LaTeX, Markdown, HTML, terminal.

In: a sentence from the i18n files (trusted LaTeX math) or text from an exercise file
(untrusted: titles, statements, answers). Out: a string safe to place in the target format.

The rule for untrusted text: ``$...$`` segments stay math, every other character is escaped
for the format; inside math TeX's tokens are sanitised (:mod:`.tex_safety`: a whitelist of commands, no
``^^``, braces that pair up), so a file can never make TeX read or write files, loop, or
leave the math it is in; and nothing from a file becomes HTML, a heading or a link in
Markdown or HTML.
"""

from __future__ import annotations

import html
import re

from robodyn.solvers.expressions.greek import GREEK_UNICODE
from robodyn.templates.tex_safety import math_typesets, sanitize_math, tex_escape_text

__all__ = ["split_math", "sanitize_math", "tex_text", "md_text", "html_text", "plain_text",
           "one_line", "latex_to_unicode"]

_MATH = re.compile(r"\$((?:[^$\\]|\\.)+?)\$", re.S)
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")
_LINE_BREAK = re.compile(r"[ \t]*[\r\n][\s]*")


def split_math(text: str) -> list[tuple[bool, str]]:
    """``[(is_math, segment), ...]`` for a text with ``$...$`` inline math."""
    parts, position = [], 0
    for match in _MATH.finditer(text):
        if match.start() > position:
            parts.append((False, text[position:match.start()]))
        parts.append((True, match.group(1)))
        position = match.end()
    if position < len(text):
        parts.append((False, text[position:]))
    return parts


def _escaped_outside_math(text: str, escape) -> str:
    """``escape`` applied to the text between ``$...$`` segments; the math is sanitised."""
    parts = []
    for is_math, segment in split_math(_CONTROL.sub("", text)):
        parts.append(f"${sanitize_math(segment)}$" if is_math else escape(segment))
    return "".join(parts)


def tex_text(text: str, *, trusted: bool = False) -> str:
    """Text for LaTeX: escaped outside math, math sanitised (untouched when trusted)."""
    if trusted:
        return text
    return _escaped_outside_math(text, tex_escape_text)


_MD_SPECIAL = re.compile(r"([\\`*_\[\]#|<>!])")
_MD_LINE_START = re.compile(r"(\n[ \t]*)([=+-])")


def md_text(text: str, *, trusted: bool = False) -> str:
    """Text for Markdown: specials backslash-escaped outside math, math sanitised."""
    if trusted:
        return text

    def escape(segment: str) -> str:
        escaped = html.escape(segment, quote=False).replace("&lt;", "<").replace("&gt;", ">")
        # a line of = or - under a line would make that line a heading: escape the mark
        return _MD_LINE_START.sub(r"\1\\\2", _MD_SPECIAL.sub(r"\\\1", escaped))
    return _escaped_outside_math(text, escape)


_MTEXT = '<math xmlns="http://www.w3.org/1998/Math/MathML" display="inline"><mtext>%s</mtext></math>'


def html_text(text: str, to_mathml, *, trusted: bool = False) -> str:
    """Text for HTML: escaped outside math; math converted by ``to_mathml(latex)``."""
    parts = []
    for is_math, segment in split_math(_CONTROL.sub("", text)):
        if is_math and not trusted and not math_typesets(segment):
            parts.append(_MTEXT % html.escape(segment))   # math TeX would reject: its text
        elif is_math:
            parts.append(to_mathml(segment if trusted else sanitize_math(segment)))
        else:
            parts.append(html.escape(segment))
    return "".join(parts)


def one_line(text: str) -> str:
    """A heading's text on one line: line breaks (and the spaces around them) are one space."""
    return _LINE_BREAK.sub(" ", text)


def plain_text(text: str) -> str:
    """Text for the terminal: control characters removed, math written in unicode."""
    parts = []
    for is_math, segment in split_math(_CONTROL.sub("", text)):
        parts.append(latex_to_unicode(segment) if is_math else segment)
    return "".join(parts)


# -- LaTeX -> unicode, for formulas and inline math on the terminal ----------------------
_SYMBOLS = {"times": "×", "cdot": "·", "ldots": "…", "dots": "…", "cdots": "⋯", "int": "∫",
            "partial": "∂", "sum": "Σ", "infty": "∞", "quad": "  ", "qquad": "    ",
            "pm": "±", "leq": "≤", "geq": "≥", "neq": "≠", "approx": "≈", "to": "→",
            "in": "∈", "{": "{", "}": "}", ",": " ", ";": " ", " ": " ", "!": "",
            "left": "", "right": "", "limits": "", "cos": "cos", "sin": "sin", "%": "%",
            "&": "&", "#": "#", "_": "_", "lbrace": "{", "rbrace": "}", "backslash": "\\",
            "circ": "°"}
_SUPER = dict(zip("0123456789+-=()nTiCe", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿᵀⁱᶜᵉ"))
_SUB = dict(zip("0123456789+-=()aeoxhklmnpstij", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₒₓₕₖₗₘₙₚₛₜᵢⱼ"))


def _script(content: str, table: dict[str, str], mark: str) -> str:
    if content and all(ch in table for ch in content):
        return "".join(table[ch] for ch in content)
    return f"{mark}{content}" if len(content) == 1 or content.isalnum() else f"{mark}({content})"


class _Reader:
    def __init__(self, tex: str):
        self.tokens = re.findall(r"\\[A-Za-z]+|\\.|\s+|.", tex, re.S)
        self.index = 0

    def group(self) -> str:
        """The next argument (braced group or one token), converted."""
        while self.index < len(self.tokens) and self.tokens[self.index].isspace():
            self.index += 1
        if self.index >= len(self.tokens):
            return ""
        if self.tokens[self.index] != "{":
            return self.convert_one()
        depth, start = 0, self.index
        while self.index < len(self.tokens):
            token = self.tokens[self.index]
            depth += token == "{"
            depth -= token == "}"
            self.index += 1
            if depth == 0:
                break
        inner = _Reader("".join(self.tokens[start + 1:self.index - 1]))
        return inner.convert()

    def convert_one(self) -> str:
        token = self.tokens[self.index]
        self.index += 1
        if token.isspace():
            return " "
        if token in ("^", "_"):
            content = self.group().strip()
            return _script(content, _SUPER if token == "^" else _SUB, token)
        if token == "{":
            self.index -= 1
            return self.group()
        if token == "&":
            return ""
        if not token.startswith("\\"):
            return token
        name = token[1:]
        if name in ("dot", "ddot"):
            return self.group() + ("\u0307" if name == "dot" else "\u0308")
        if name in ("mathbf", "mathrm", "text", "mathit", "boldsymbol", "operatorname"):
            return self.group()
        if name == "frac":
            top, bottom = self.group(), self.group()
            wrap = lambda s: s if len(s) <= 1 or s.isalnum() else f"({s})"
            return f"{wrap(top)}/{wrap(bottom)}"
        if name == "sqrt":
            return f"√({self.group()})"
        if name in ("begin", "end"):
            environment = self.group()
            return "[" if name == "begin" and "matrix" in environment else (
                "]" if "matrix" in environment else "")
        if name == "\\":
            return "; "
        if name in GREEK_UNICODE:
            return GREEK_UNICODE[name]
        return _SYMBOLS.get(name, name)

    def convert(self) -> str:
        out = []
        while self.index < len(self.tokens):
            out.append(self.convert_one())
        return "".join(out)


def latex_to_unicode(tex: str) -> str:
    r"""Terminal form of a LaTeX formula: ``\dot{\omega}_{2}^{2}`` -> ``ω̇₂²``."""
    tex = tex.replace("^{\\circ}", "\\circ")   # degrees: a plain ° rather than a superscript
    return re.sub(r" {2,}", " ", _Reader(tex).convert()).strip()
