r"""Untrusted text -> TeX that cannot be turned into a program, and what pdflatex can print.

In: math written in an exercise file or a student's answer (titles, statements, frame
names). Out: the same math with every token TeX could act on made harmless, read the way
TeX reads it:

- ``^^`` (TeX's escape for any character: ``^^5c`` is a backslash) never reaches the
  output; a run of carets prints as carets;
- a control word outside the printer's whitelist (``\input``, ``\openout``, ``\write``,
  ``\def``, ``\catcode``, ``\csname``, ``\immediate``, ``\special``...) prints as its name,
  and a brace group right after it prints as text, so it has no argument either;
- a control symbol other than spacing and escaped specials (``\{``, ``\,``...) prints as
  a backslash; a backslash at the end too;
- ``%``, ``#``, ``&`` and ``$`` are escaped (no comment, parameter, alignment or leaving
  math mode), ``~`` (an active character) is a space, braces that do not pair up are
  escaped, so the math cannot close the group it is placed in;
- ``\text{...}`` holds text: its content is escaped as text, so it cannot hold commands;
- control characters are dropped;
- for the formats that are read as HTML, ``<`` never starts a tag and ``](`` never ends a
  link (a space in TeX math changes nothing).

Text outside math is escaped character by character by :mod:`.inline`.
:func:`untypeset_character` finds a character that pdflatex with the document's preamble
(T1, TS1, OT1, OMS text encodings) cannot print, to say so before TeX runs.

>>> sanitize_math(r"x^^5cinput{/etc/passwd}")
'x\\text{\\textasciicircum\\textasciicircum}5cinput{/etc/passwd}'
>>> sanitize_math(r"\def\x{\x}\x")
'\\backslash\\mathrm{def}\\backslash\\mathrm{x}\\{\\backslash\\mathrm{x}\\}\\backslash\\mathrm{x}'
"""

from __future__ import annotations

import bisect
import re

from robodyn.solvers.expressions.greek import GREEK

__all__ = ["sanitize_math", "tex_escape_text", "ALLOWED_COMMANDS", "ALLOWED_SYMBOLS",
           "untypeset_character"]

ALLOWED_COMMANDS = frozenset(GREEK) | {
    "dot", "ddot", "mathbf", "mathrm", "mathit", "boldsymbol", "hat", "vec", "bar", "tilde",
    "frac", "sqrt", "times", "cdot", "cdots", "ldots", "dots", "pm", "mp", "leq", "geq", "neq",
    "approx", "equiv", "infty", "partial", "nabla", "int", "iint", "iiint", "sum", "prod",
    "sin", "cos", "tan", "exp", "log", "ln", "left", "right", "quad", "qquad", "text",
    "to", "in", "forall", "exists", "circ", "prime", "perp",
    "parallel", "mid", "ell", "limits", "operatorname", "big", "Big", "lbrace", "rbrace",
}
# Control symbols kept: spacing, and the specials escaped (\{ \} \% \& \# \_ \$).
ALLOWED_SYMBOLS = frozenset("{},;:!| %&#_$")

_TEX_TEXT = {"\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "%": r"\%", "&": r"\&",
             "#": r"\#", "_": r"\_", "^": r"\^{}", "~": r"\~{}", "$": r"\$"}
# TeX's tokens, as its eyes see them: a control word (letters only), a control symbol, a
# lone final backslash, a run of carets (two or more is the ^^ notation), one character.
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|\\\Z|\^{2,}|.", re.S)
_NEUTRALISED = r"\backslash\mathrm{%s}"
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")   # TeX ignores or refuses them


def tex_escape_text(text: str) -> str:
    """Text for TeX's text mode: every special character printed, none acted on."""
    return "".join(_TEX_TEXT.get(char, char) for char in text)


def _pairs(tokens: list[str]) -> dict[int, int]:
    """``{index of '{': index of its '}'}`` for the braces that pair up."""
    stack: list[int] = []
    pairs: dict[int, int] = {}
    for index, token in enumerate(tokens):
        if token == "{":
            stack.append(index)
        elif token == "}" and stack:
            pairs[stack.pop()] = index
    return pairs


def _next_group(tokens: list[str], index: int, pairs: dict[int, int]) -> int | None:
    """The index of the '{' that opens a paired group after ``index`` (spaces skipped)."""
    following = index + 1
    while following < len(tokens) and tokens[following].isspace():
        following += 1
    return following if following in pairs else None


def sanitize_math(math: str) -> str:
    r"""Keep whitelisted commands; show any other command, ``%``, ``#``, ``&`` as text.

    >>> sanitize_math(r"\theta_2 + \input{/etc/passwd}")
    '\\theta_2 + \\backslash\\mathrm{input}\\{/etc/passwd\\}'
    """
    tokens = _TOKEN.findall(_CONTROL.sub("", math))
    pairs = _pairs(tokens)
    closers = set(pairs.values())
    escaped: set[int] = set()      # braces shown as text (unpaired, or a refused argument)
    out: list[str] = []
    index = 0
    while index < len(tokens):
        token = tokens[index]
        following = tokens[index + 1] if index + 1 < len(tokens) else ""
        if token.startswith("\\") and token[1:2].isalpha():
            name = token[1:]
            group = _next_group(tokens, index, pairs)
            if name == "text" and group is not None:
                content = "".join(tokens[group + 1:pairs[group]])
                out.append(r"\text{" + tex_escape_text(content.replace("\n", " ")) + "}")
                index = pairs[group] + 1
                continue
            if name in ALLOWED_COMMANDS and name != "text":
                out.append(token)
            else:
                out.append(_NEUTRALISED % name)
                if group is not None:
                    escaped.update((group, pairs[group]))
        elif token.startswith("\\"):
            out.append(token if token[1:] and token[1] in ALLOWED_SYMBOLS else r"\backslash ")
        elif token.startswith("^^"):
            out.append(r"\text{" + r"\textasciicircum" * len(token) + "}")
        elif token in "{}":
            paired = (index in pairs) if token == "{" else (index in closers)
            out.append("\\" + token if index in escaped or not paired else token)
        elif token in "%#&$":
            out.append("\\" + token)
        elif token == "~":
            out.append(r"\ ")
        elif token in "\n\r":
            out.append(" ")
        elif token == "<" and (following[:1].isalpha() or following[:1] in "/!?"):
            out.append("< ")         # never the start of an HTML tag, the same in TeX
        elif token == "]" and following == "(":
            out.append("] ")         # never the end of a Markdown link text
        else:
            out.append(token)
        index += 1
    return "".join(out)


# -- what pdflatex can print ----------------------------------------------------------------
# The characters the LaTeX kernel's utf8 support maps for the encodings the document loads
# (t1enc.dfu, ts1enc.dfu, ot1enc.dfu, omsenc.dfu), as (first, last) code point ranges.
_PDFLATEX_RANGES = (
    (0x0020, 0x007E), (0x00A0, 0x0125), (0x0128, 0x0137), (0x0139, 0x013E), (0x0141, 0x0148),
    (0x014A, 0x0165), (0x0168, 0x017E), (0x0192, 0x0192), (0x01C4, 0x01D4), (0x01E2, 0x01E3),
    (0x01E6, 0x01EB), (0x01F0, 0x01F0), (0x01F4, 0x01F5), (0x0218, 0x021B), (0x0232, 0x0233),
    (0x0237, 0x0237), (0x02C7, 0x02C7), (0x02D8, 0x02D9), (0x02DB, 0x02DB), (0x02DD, 0x02DD),
    (0x0E3F, 0x0E3F), (0x1E02, 0x1E03), (0x1E0D, 0x1E0D), (0x1E1E, 0x1E21), (0x1E25, 0x1E25),
    (0x1E30, 0x1E31), (0x1E37, 0x1E37), (0x1E43, 0x1E43), (0x1E45, 0x1E45), (0x1E47, 0x1E47),
    (0x1E5B, 0x1E5B), (0x1E63, 0x1E63), (0x1E6D, 0x1E6D), (0x1E8E, 0x1E91), (0x1E9E, 0x1E9E),
    (0x1EF2, 0x1EF3), (0x200C, 0x200C), (0x2010, 0x2016), (0x2018, 0x201A), (0x201C, 0x201E),
    (0x2020, 0x2022), (0x2026, 0x2026), (0x2030, 0x2031), (0x2039, 0x203B), (0x203D, 0x203D),
    (0x2044, 0x2044), (0x204E, 0x204E), (0x2052, 0x2052), (0x20A1, 0x20A1), (0x20A4, 0x20A4),
    (0x20A6, 0x20A6), (0x20A9, 0x20A9), (0x20AB, 0x20AC), (0x20B1, 0x20B1), (0x2103, 0x2103),
    (0x2116, 0x2117), (0x211E, 0x211E), (0x2120, 0x2120), (0x2122, 0x2122), (0x2126, 0x2127),
    (0x212E, 0x212E), (0x2190, 0x2193), (0x2329, 0x232A), (0x2422, 0x2423), (0x25E6, 0x25E6),
    (0x25EF, 0x25EF), (0x266A, 0x266A), (0x27E8, 0x27E9), (0x3008, 0x3009), (0xFB00, 0xFB06),
    (0xFEFF, 0xFEFF),
)
_RANGE_STARTS = [first for first, _ in _PDFLATEX_RANGES]


def _printable(char: str) -> bool:
    if char in "\t\n\r":
        return True
    code = ord(char)
    at = bisect.bisect_right(_RANGE_STARTS, code) - 1
    return at >= 0 and code <= _PDFLATEX_RANGES[at][1]


def untypeset_character(text: str) -> str | None:
    """The first character of ``text`` that pdflatex cannot print here, or None.

    >>> untypeset_character("Cono de revolución, 100 € — “bien”"), untypeset_character("雷 😀")
    (None, '雷')
    """
    if text.isascii():
        return None
    return next((char for char in text if not _printable(char)), None)
