"""latex2mathml's MathML rewritten for MathML Core (what Chromium draws): the tree itself."""

import xml.etree.ElementTree as ET

import pytest

from robodyn.templates.html_math import inline_mathml, rows_mathml
from robodyn.templates.mathml_core import styled

NS = "{http://www.w3.org/1998/Math/MathML}"


def tree(latex: str) -> ET.Element:
    return ET.fromstring(inline_mathml(latex))


def find(root: ET.Element, tag: str) -> list[ET.Element]:
    return list(root.iter(NS + tag)) or list(root.iter(tag))


def local(element: ET.Element) -> str:
    return element.tag.rsplit("}", 1)[-1]


def test_a_transposed_matrix_is_the_base_of_its_superscript():
    sup, = find(tree(r"\begin{pmatrix}1 & 0\\0 & 1\end{pmatrix}^{T} \mathbf{x}"), "msup")
    base, script = list(sup)
    assert local(base) == "mrow"
    assert [local(c) for c in base] == ["mo", "mtable", "mo"]
    assert "".join(script.itertext()) == "T"


def test_a_script_of_one_node_is_left_alone():
    sub, = find(tree(r"\dot{q}_{2}"), "msub")
    assert [local(c) for c in sub] == ["mover", "mrow"]


@pytest.mark.parametrize("latex, text", [
    (r"\boldsymbol{\omega}", "\U0001D74E"),        # bold italic small omega
    (r"\boldsymbol{\Omega}", "\U0001D734"),
    (r"\boldsymbol{\varphi}", "\U0001D74B"),    # φ, not the phi symbol ϕ
    (r"\mathbf{p}", "\U0001D429"),
])
def test_bold_letters_are_unicode_bold_not_an_ignored_mathvariant(latex, text):
    mi, = find(tree(latex), "mi")
    assert mi.text == text and "mathvariant" not in mi.attrib


def test_styled_letters():
    assert styled("ωa1", "bold") == "\U0001D6DA\U0001D41A\U0001D7CF"
    assert styled("h", "italic") == "\u210e"
    assert styled("\u03d5\u03b8", "bold-italic") == "\U0001D753\U0001D73D"


def test_parentheses_around_one_line_do_not_stretch_around_a_fraction_they_do():
    flat = find(tree(r"\left(z - h\right)^{2}"), "mo")
    fences = [mo for mo in flat if mo.get("fence") == "true"]
    assert [mo.get("stretchy") for mo in fences] == ["false", "false"]
    assert all(mo.get("lspace") == "0" and mo.get("rspace") == "0" for mo in fences)
    tall = [mo for mo in find(tree(r"\left(\frac{a}{2}\right)"), "mo") if mo.get("fence")]
    assert [mo.get("stretchy") for mo in tall] == ["true", "true"]


def test_a_sign_that_opens_a_group_is_a_prefix_one_between_terms_it_is_not():
    forms = [mo.get("form") for mo in find(tree(r"a = - g + \left(- x + y\right)"), "mo")
             if mo.text in ("+", "\u2212")]
    assert forms == ["prefix", None, "prefix", None]
    after_matrix = [mo.get("form") for mo in find(tree(r"\begin{pmatrix}a\end{pmatrix} - b"), "mo")
                    if mo.text == "\u2212"]
    assert after_matrix == [None]


def test_the_dh_table_keeps_its_header_and_column_rules():
    table, = find(tree(r"\begin{array}{c|cc} i & a & d \\ \hline 1 & 0 & L_{1} \\ 2 & 0 & 0"
                       r"\end{array}"), "mtable")
    assert table.get("class") == "ruled" and "columnlines" not in table.attrib
    rows = find(table, "mtr")
    assert [row.get("class") for row in rows] == ["rule-below", None, None]
    assert [[cell.get("class") for cell in find(row, "mtd")] for row in rows] == \
        [["rule-right", None, None]] * 3


def test_aligned_rows_are_one_table_aligned_at_the_equals():
    root = ET.fromstring(rows_mathml([r"\tau_{1} &= m \ddot{d}_{1}", r"&\quad + g"]))
    assert root.get("display") == "block"
    rows = find(root, "mtr")
    assert len(rows) == 2 and all(len(find(row, "mtd")) == 2 for row in rows)
