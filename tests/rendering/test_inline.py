"""Inline text for each format (templates/inline.py): math kept, everything else escaped."""

from robodyn.templates.html_math import inline_mathml
from robodyn.templates.inline import (
    html_text, latex_to_unicode, md_text, one_line, plain_text, split_math, tex_text,
)


def test_split_math_finds_dollar_segments_and_escaped_dollars():
    assert split_math(r"Sea $I_{xx}$ y $\$5$ fin") == [
        (False, "Sea "), (True, "I_{xx}"), (False, " y "), (True, r"\$5"), (False, " fin")]
    assert split_math("sin math") == [(False, "sin math")]


def test_tex_text_escapes_text_and_keeps_math():
    assert tex_text(r"100% & #1 a_b ~ ^ \x {y} $\theta_2$") == (
        r"100\% \& \#1 a\_b \~{} \^{} \textbackslash{}x \{y\} $\theta_2$")
    assert tex_text(r"\input{x}", trusted=True) == r"\input{x}"


def test_an_unmatched_dollar_is_printed():
    assert tex_text("cost: 5$") == r"cost: 5\$"


def test_md_text_escapes_markdown_and_html_outside_math():
    assert md_text("*a* [b](c) <i> # d") == r"\*a\* \[b\](c) \<i\> \# d"
    assert md_text("a & b") == "a &amp; b"


def test_md_text_never_makes_a_heading_from_an_underline():
    assert md_text("Title\n===\n- item\n+ more") == "Title\n\\===\n\\- item\n\\+ more"
    assert md_text("a - b = c") == "a - b = c"


def test_md_math_cannot_open_a_tag_or_end_a_link():
    assert md_text("$<script>$") == "$< script>$"
    assert md_text("$[a](b)$") == "$[a] (b)$"
    assert md_text("$a < b$") == "$a < b$"


def test_html_text_escapes_text_and_converts_math():
    html = html_text("<b>x</b> $\\alpha$", inline_mathml)
    assert html.startswith("&lt;b&gt;x&lt;/b&gt; <math")
    assert "<mi>α</mi>" in html


def test_html_math_latex2mathml_cannot_read_is_shown_as_text():
    html = html_text(r"$\frac$ and $<img onerror=alert(1)>$", inline_mathml)
    assert "<mtext>\\frac</mtext>" in html
    assert "<img" not in html and "&lt;" in html


def test_plain_text_writes_math_in_unicode_and_drops_control_characters():
    assert plain_text("a\x07b $\\theta_2^2$") == "ab θ₂²"
    assert latex_to_unicode(r"\dot{\omega}_{2}^{2}") == "ω̇₂²"
    assert latex_to_unicode(r"\frac{a+b}{2} \cdot \varphi") == "(a+b)/2 · φ"


def test_one_line_joins_the_lines_of_a_heading():
    assert one_line("Cono\n  de revolución\r\n# uno") == "Cono de revolución # uno"
    assert one_line("a  b") == "a  b"
