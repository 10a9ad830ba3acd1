"""latex2mathml's MathML -> MathML Core, the subset Chromium renders.

latex2mathml writes some MathML that browsers implementing MathML Core (Chromium,
Firefox) do not draw as the PDF does; :func:`to_core` rewrites a ``<math>`` tree in place:

- a script whose base is several nodes (``\\begin{pmatrix}...\\end{pmatrix}^{T}`` gives
  ``<msup>( table ) T</msup>``, four children) gets its base wrapped in one ``<mrow>``, so
  the ``T`` is a superscript of the whole matrix, not a stray letter;
- ``mathvariant`` other than ``normal`` (``\\boldsymbol{\\omega}``) is ignored by MathML
  Core: the letters become the Unicode mathematical alphanumerics (𝝎, 𝐩);
- ``\\left( \\right)`` around one line of math (``(z - h)``) is drawn at the text's size:
  Chromium pads a stretchy parenthesis even when it does not stretch (``( z − h )``); around
  a fraction, a matrix or limits it stays stretchy;
- a sign that opens a group (after ``(``, ``=`` or another operator: ``(−x + y)``,
  ``= −g``) is a prefix, as TeX reads it, not a binary operator with space on both sides;
- ``columnlines`` / ``rowlines`` of an ``array`` (``c|c``, ``\\hline``) become classes on
  the table and its cells, drawn by the page's CSS (``mtable.ruled``, ``mtd.rule-right``,
  ``mtr.rule-below``).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

__all__ = ["to_core"]

# Number of children a script element has when its base is one node.
_SCRIPT_ARITY = {"msub": 2, "msup": 2, "mover": 2, "munder": 2, "msubsup": 3, "munderover": 3}

# First code point of each run of mathematical alphanumerics (Unicode block 1D400).
_LATIN = {"bold": (0x1D400, 0x1D41A), "bold-italic": (0x1D468, 0x1D482),
          "italic": (0x1D434, 0x1D44E)}
_GREEK = {"bold": (0x1D6A8, 0x1D6C2), "bold-italic": (0x1D71C, 0x1D736),
          "italic": (0x1D6E2, 0x1D6FC)}
_GREEK_SYMBOLS = "\u2202\u03f5\u03d1\u03f0\u03d5\u03f1\u03d6"   # ∂ ϵ ϑ ϰ ϕ ϱ ϖ, after ω
_DIGITS_BOLD = 0x1D7CE
# Letters Unicode encodes elsewhere (italic h is the Planck constant).
_HOLES = {("italic", "h"): "\u210e"}


def _styled_char(char: str, variant: str) -> str:
    if (variant, char) in _HOLES:
        return _HOLES[variant, char]
    code = ord(char)
    if variant in _LATIN:
        upper, lower = _LATIN[variant]
        if "A" <= char <= "Z":
            return chr(upper + code - ord("A"))
        if "a" <= char <= "z":
            return chr(lower + code - ord("a"))
        capital, small = _GREEK[variant]
        if 0x391 <= code <= 0x3A9 and code != 0x3A2:
            return chr(capital + code - 0x391)
        if 0x3B1 <= code <= 0x3C9:
            return chr(small + code - 0x3B1)
        if char in _GREEK_SYMBOLS:
            return chr(small + 25 + _GREEK_SYMBOLS.index(char))
        if variant == "bold" and "0" <= char <= "9":
            return chr(_DIGITS_BOLD + code - ord("0"))
    return char


def styled(text: str, variant: str) -> str:
    """``text`` in a ``mathvariant`` as Unicode letters: ``styled("ω", "bold-italic")`` is 𝝎."""
    return "".join(_styled_char(char, variant) for char in text)


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _wrap_base(element: ET.Element, tag: str) -> None:
    arity = _SCRIPT_ARITY[tag]
    children = list(element)
    if len(children) <= arity:
        return
    base_count = len(children) - (arity - 1)
    base = ET.Element("mrow")
    base.extend(children[:base_count])
    for child in children[:base_count]:
        element.remove(child)
    element.insert(0, base)


def _lines(spec: str | None, count: int) -> list[bool]:
    """``columnlines="solid none"`` -> a line after each of ``count`` cells (last value repeats)."""
    if not spec:
        return [False] * count
    values = spec.split()
    return [values[min(k, len(values) - 1)] != "none" for k in range(count)]


def _table_rules(table: ET.Element) -> None:
    columns, rows = table.attrib.pop("columnlines", None), table.attrib.pop("rowlines", None)
    if columns is None and rows is None:
        return
    table.set("class", "ruled")
    table_rows = [row for row in table if _local(row.tag) == "mtr"]
    below = _lines(rows, max(len(table_rows) - 1, 0))
    for index, row in enumerate(table_rows):
        if index < len(below) and below[index]:
            row.set("class", "rule-below")
        cells = [cell for cell in row if _local(cell.tag) == "mtd"]
        right = _lines(columns, max(len(cells) - 1, 0))
        for k, cell in enumerate(cells[:-1]):
            if right[k]:
                cell.set("class", "rule-right")


# What needs a parenthesis taller than the text's.
_TALL = frozenset({"mfrac", "mtable", "munderover", "munder", "msqrt", "mroot"})


def _fences(row: ET.Element) -> None:
    """``<mrow><mo fence>(</mo> ... <mo fence>)</mo></mrow>``: stretchy only around tall math."""
    children = list(row)
    if len(children) < 2 or not all(_local(c.tag) == "mo" and c.get("fence") == "true"
                                    for c in (children[0], children[-1])):
        return
    inner = [node for child in children[1:-1] for node in child.iter()]
    tall = any(_local(node.tag) in _TALL for node in inner) or any(
        _local(node.tag) == "mo" and node.get("fence") == "true" and node.get("stretchy") == "true"
        for node in inner)
    for fence in (children[0], children[-1]):
        fence.set("lspace", "0")
        fence.set("rspace", "0")
        fence.set("stretchy", "true" if tall else "false")


_SIGNS = frozenset("+-\u2212\u00b1\u2213")
_CLOSING = frozenset(")]}|\u2016\u27e9")


def _unary_signs(element: ET.Element) -> None:
    previous = None
    for child in element:
        if (_local(child.tag) == "mo" and (child.text or "") in _SIGNS and previous is not None
                and _local(previous.tag) == "mo" and previous.get("form") != "postfix"
                and (previous.text or "") not in _CLOSING):
            child.set("form", "prefix")
        previous = child


def to_core(math: ET.Element) -> ET.Element:
    """Rewrite latex2mathml's ``<math>`` tree for MathML Core (in place); returns it."""
    # Children before parents, so an inner script is whole before its parent is wrapped.
    for element in reversed(list(math.iter())):
        tag = _local(element.tag)
        if tag in _SCRIPT_ARITY:
            _wrap_base(element, tag)
        elif tag == "mtable":
            _table_rules(element)
        elif tag == "mrow":
            _fences(element)
        _unary_signs(element)
        variant = element.get("mathvariant")
        if variant in _LATIN and tag in ("mi", "mn"):
            element.text = styled(element.text or "", variant)
            del element.attrib["mathvariant"]
    return math
