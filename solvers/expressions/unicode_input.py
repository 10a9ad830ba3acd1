"""Unicode spellings in a formula -> the ASCII the lexers read.

``θ`` is ``theta`` (``\\theta`` in LaTeX), ``·`` and ``×`` are ``*``, ``−`` is ``-``, ``x²³``
is ``x^23``, ``x⁻¹`` is ``x^-1``, ``m₂`` is ``m2`` (``m_2`` in LaTeX), and the Unicode
spaces are spaces. ``origin[k]`` keeps the original offset of every output character, so
that an error still points into the text as it was written.

>>> normalize("2·θ²", latex=False)[0]
'2*theta^2'
"""

from __future__ import annotations

from robodyn.solvers.expressions.greek import UNICODE_NAMES

__all__ = ["normalize"]

_UNICODE_OPERATORS = {"·": "*", "⋅": "*", "×": "*", "∗": "*", "−": "-", "–": "-", "÷": "/"}
_SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹", "0123456789"))
_SUBSCRIPTS = dict(zip("₀₁₂₃₄₅₆₇₈₉", "0123456789"))
_UNICODE_SPACES = frozenset("\u00a0\u2002\u2003\u2004\u2005\u2006\u2007\u2008\u2009\u200a\u202f\u205f\u3000")


def normalize(text: str, latex: bool) -> tuple[str, list[int]]:
    """Map Unicode spellings to ASCII; ``origin[k]`` is the original offset of character k."""
    if text.isascii():
        return text, list(range(len(text) + 1))
    pieces: list[str] = []
    origin: list[int] = []
    for index, char in enumerate(text):
        if char in UNICODE_NAMES:
            name = UNICODE_NAMES[char]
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

