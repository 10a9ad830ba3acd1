r"""LaTeX math -> MathML for the HTML format (latex2mathml, pure Python, no network).

latex2mathml does not know ``aligned``, so a chain's rows are laid out here as an
``<mtable>``: each row is split at its top-level ``&`` and every cell converted on its own.
Its MathML is then rewritten for what browsers draw (:mod:`.mathml_core`: the base of a
transposed matrix, bold Greek, fences, table rules).
"""

from __future__ import annotations

import html
import re
import xml.etree.ElementTree as ET

from latex2mathml.converter import convert_to_element

from robodyn.templates.mathml_core import to_core

__all__ = ["inline_mathml", "rows_mathml"]

_NS = "http://www.w3.org/1998/Math/MathML"


def _cells(row: str) -> list[str]:
    """Split a row at ``&`` outside braces and environments (``\\&`` stays literal)."""
    cells, current, depth = [], [], 0
    for token in re.findall(r"\\[A-Za-z]+|\\.|[^\\]", row, re.S):
        depth += token in ("{", r"\begin")
        depth -= token in ("}", r"\end")
        if token == "&" and depth == 0:
            cells.append("".join(current))
            current = []
        else:
            current.append(token)
    cells.append("".join(current))
    return cells


def _decoded(element: ET.Element) -> ET.Element:
    # latex2mathml stores characters as entity text ("&#x003B8;"); decode them so that
    # ElementTree escapes real characters once, not the entities twice.
    for node in element.iter():
        if node.text:
            node.text = html.unescape(node.text)
    return element


def _element(latex: str) -> ET.Element:
    """latex2mathml's ``<math>``; math it cannot read (``\\frac`` alone, a lone ``^``, from
    an exercise file) is shown as its text rather than stopping the document."""
    try:
        return to_core(_decoded(convert_to_element(latex)))
    except Exception:   # latex2mathml raises many kinds of errors, all on unreadable math
        math = ET.Element("math", {"xmlns": _NS, "display": "inline"})
        ET.SubElement(math, "mtext").text = latex
        return math


def _children(latex: str) -> list[ET.Element]:
    return list(_element(latex)) if latex.strip() else []


def inline_mathml(latex: str) -> str:
    """One ``<math>`` element for inline math."""
    return ET.tostring(_element(latex), encoding="unicode")


def rows_mathml(rows: list[str] | tuple[str, ...]) -> str:
    """A display ``<math>`` with the rows of an aligned chain, aligned at the ``&``."""
    math = ET.Element("math", {"xmlns": _NS, "display": "block"})
    table = ET.SubElement(math, "mtable", {"class": "chain", "columnalign": "right left",
                                           "columnspacing": "0", "displaystyle": "true"})
    for row in rows:
        cells = _cells(row)
        tr = ET.SubElement(table, "mtr")
        for index, cell in enumerate(cells[:2] if len(cells) > 1 else ["", cells[0]]):
            td = ET.SubElement(tr, "mtd", {"columnalign": "right" if index == 0 else "left"})
            row_element = ET.SubElement(td, "mrow")
            row_element.extend(_children(cell))
    return ET.tostring(math, encoding="unicode")
