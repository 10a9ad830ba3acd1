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
- math that would still stop TeX (``x^2^3``, ``x_1_2``, ``\left(`` without ``\right``,
  ``\frac{1}``, ``\sqrt`` or ``x^`` at the end) is shown whole as escaped ``\text{...}``,
  so one mistyped formula never stops a document (:func:`math_typesets` says which);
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

__all__ = ["sanitize_math", "math_typesets", "tex_escape_text", "ALLOWED_COMMANDS",
           "ALLOWED_SYMBOLS", "untypeset_character"]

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
    r"""Keep whitelisted commands; show any other command, ``%``, ``#``, ``&`` as text; math
    TeX would still reject (``x^2^3``, ``\frac{1}``...) is shown whole as ``\text{...}``.

    >>> sanitize_math(r"\theta_2 + \input{/etc/passwd}")
    '\\theta_2 + \\backslash\\mathrm{input}\\{/etc/passwd\\}'
    >>> sanitize_math(r"x^2^3")
    '\\text{x\\^{}2\\^{}3}'
    """
    safe = _sanitized(math)
    return safe if _typesets(safe) else _as_text(math)


def math_typesets(math: str) -> bool:
    """False when :func:`sanitize_math` shows ``math`` as text (TeX would reject it)."""
    return _typesets(_sanitized(math))


def _sanitized(math: str) -> str:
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
                out.append(r"\text{" + _inert_markup(tex_escape_text(content.replace("\n", " "))) + "}")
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


# -- math TeX would reject --------------------------------------------------------------------
# What the whitelist leaves can still be math TeX stops on (x^2^3, x_1_2, \left( alone,
# \frac{1}, \sqrt, x^ at the end...): one such statement would stop the whole set's PDF.
# :func:`_typesets` reads the sanitised math the way TeX builds its lists and says whether
# it is well formed; if not, the formula is shown as text, so it compiles (and still says
# what the file wrote). It is strict: math it does not know to be fine becomes text.
_ARGUMENTS = {"frac": 2, "sqrt": 1, "dot": 1, "ddot": 1, "hat": 1, "vec": 1, "bar": 1,
              "tilde": 1, "mathbf": 1, "mathrm": 1, "mathit": 1, "boldsymbol": 1,
              "operatorname": 1, "text": 1}
_DELIMITERS = frozenset(["(", ")", "[", "]", ".", "|", "/", "<", ">", r"\{", r"\}", r"\|",
                         r"\lbrace", r"\rbrace"])
_OPERATORS = frozenset(r"\sum \prod \int \iint \iiint \sin \cos \tan \exp \log \ln".split())
# A script or a command's argument not in braces is one character or one of these: a
# symbol that is one math character. Others are macros that take their own arguments or
# look ahead (amsmath's \sum is \DOTSB\sum@\slimits@: x^\sum would split it).
_SIMPLE_COMMANDS = frozenset(["\\" + name for name in (*GREEK, *(
    "times cdot pm mp leq geq approx equiv infty partial nabla to in forall exists circ "
    "prime perp parallel mid ell backslash lbrace rbrace").split())]) | {
    r"\{", r"\}", r"\|", r"\&", r"\%", r"\#"}
_NOT_AN_ARGUMENT = frozenset(["}", "]", "^", "_", "'", "&", "#", "$", "~"])
_MAX_DEPTH = 50                  # TeX allows 255 grouping levels; no formula needs 50


class _Rejected(Exception):
    """Math TeX would stop on."""


def _typesets(math: str) -> bool:
    tokens = [token for token in _TOKEN.findall(math) if not token.isspace()]
    try:
        end = _math_list(tokens, 0, (), 0)
    except _Rejected:
        return False
    return end == len(tokens)


def _math_list(tokens: list[str], index: int, stop: tuple[str, ...], depth: int) -> int:
    """Read a math list from ``index`` to the first token in ``stop`` (or the end); return
    that token's index. Tracks the current atom's scripts: one superscript, one subscript."""
    if depth > _MAX_DEPTH:
        raise _Rejected
    sup = sub = operator = False
    while index < len(tokens) and tokens[index] not in stop:
        token = tokens[index]
        if token in ("^", "_"):
            if (sup if token == "^" else sub):
                raise _Rejected                     # double superscript or subscript
            sup, sub = sup or token == "^", sub or token == "_"
            index = _argument(tokens, index + 1, depth)
            continue
        if token == "'":                           # a prime is a superscript; ^ joins it
            if sup:
                raise _Rejected
            sup = True
            while index < len(tokens) and tokens[index] == "'":
                index += 1
            if index < len(tokens) and tokens[index] == "^":
                index = _argument(tokens, index + 1, depth)
            continue
        if token == r"\limits":
            if not operator:
                raise _Rejected                     # limits follow a math operator only
            index += 1
            continue
        index = _atom(tokens, index, depth)
        sup = sub = False
        operator = token in _OPERATORS
    return index


def _atom(tokens: list[str], index: int, depth: int) -> int:
    """Read one atom at ``index`` (a group, \\left...\\right, a command and its arguments)."""
    token = tokens[index]
    if token in ("}", r"\right", "&", "#", "$"):
        raise _Rejected                             # unbalanced, or an alignment
    if token == "{":
        return _closed(tokens, index + 1, "}", depth)
    if token == r"\text":
        return _skip_group(tokens, index + 1)
    if token == r"\left":
        _delimiter(tokens, index + 1)
        end = _math_list(tokens, index + 2, (r"\right", "}"), depth + 1)
        if end >= len(tokens) or tokens[end] != r"\right":
            raise _Rejected
        _delimiter(tokens, end + 1)
        return end + 2
    if token in (r"\big", r"\Big"):
        _delimiter(tokens, index + 1)
        return index + 2
    index += 1
    if token == r"\sqrt" and index < len(tokens) and tokens[index] == "[":
        close = _optional_end(tokens, index + 1)   # TeX's: the first ] outside braces
        if _math_list(tokens[:close], index + 1, (), depth + 1) != close:
            raise _Rejected
        index = close + 1
    for _ in range(_ARGUMENTS.get(token[1:], 0) if token.startswith("\\") else 0):
        index = _argument(tokens, index, depth)
    return index


def _argument(tokens: list[str], index: int, depth: int) -> int:
    if index >= len(tokens) or tokens[index] in _NOT_AN_ARGUMENT or (
            tokens[index].startswith("\\") and tokens[index] not in _SIMPLE_COMMANDS):
        raise _Rejected                             # x^ at the end, \frac{1}, \sqrt...
    return _closed(tokens, index + 1, "}", depth) if tokens[index] == "{" else index + 1


def _closed(tokens: list[str], index: int, closer: str, depth: int) -> int:
    end = _math_list(tokens, index, (closer, "}") if closer != "}" else ("}",), depth + 1)
    if end >= len(tokens) or tokens[end] != closer:
        raise _Rejected
    return end + 1


def _optional_end(tokens: list[str], index: int) -> int:
    level = 0
    for at in range(index, len(tokens)):
        level += {"{": 1, "}": -1}.get(tokens[at], 0)
        if level < 0:
            break
        if level == 0 and tokens[at] == "]":
            return at
    raise _Rejected


def _skip_group(tokens: list[str], index: int) -> int:
    """Past the brace group at ``index`` (the sanitiser's ``\\text{...}``, already text)."""
    if index >= len(tokens) or tokens[index] != "{":
        raise _Rejected
    level = 0
    for at in range(index, len(tokens)):
        level += {"{": 1, "}": -1}.get(tokens[at], 0)
        if level == 0:
            return at + 1
    raise _Rejected


def _delimiter(tokens: list[str], index: int) -> None:
    if index >= len(tokens) or tokens[index] not in _DELIMITERS:
        raise _Rejected


def _as_text(math: str) -> str:
    """The whole formula as text: every character printed, none acted on."""
    text = tex_escape_text(_CONTROL.sub("", math).replace("\n", " ").replace("\r", " "))
    return r"\text{" + _inert_markup(text) + "}"


def _inert_markup(text: str) -> str:
    """Text inside math as HTML and Markdown read it too: ``<`` never opens a tag and
    ``](`` never closes a link (TeX prints both the same with the space)."""
    return re.sub(r"<(?=[A-Za-z/!?])", "< ", text).replace("](", "] (")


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
