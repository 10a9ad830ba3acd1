r"""Math from exercise files that TeX would reject (x^2^3, x_1_2, \left( alone, \frac{1},
\sqrt, a trailing ^...) comes out of the sanitiser as something pdflatex compiles, so one
mistyped statement never stops a set's PDF; valid math comes out unchanged."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
import typer
from hypothesis import given, settings, strategies as st
from typer.testing import CliRunner

from robodyn.cli.render_command import register
from support.cli_apps import app_with
from robodyn.templates.inline import html_text, tex_text
from robodyn.templates.html_math import inline_mathml
from robodyn.templates.tex_safety import math_typesets, sanitize_math

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
needs_pdflatex = pytest.mark.skipif(not (shutil.which("pdflatex") and shutil.which("pdftotext")),
                                    reason="needs pdflatex and poppler's pdftotext")
REJECTED = [
    "x^2^3", "x_1_2", "x^{2}^{3}", r"\left( x", r"x \right)", r"\frac{1}", r"\sqrt", "x^",
    "x_", r"{\left( x } \right)", r"\big x", r"x\limits", "x^2'", r"\sqrt[3",
    r"\left x \right)", r"\hat", r"\mathbf", r"\frac{1}^{2}", r"x^\left( y \right)",
    "{" * 300 + "x" + "}" * 300, r"\sqrt[\left( x \right]]{y}",
]
# Already made harmless character by character (escaped), and so compiled as math.
ESCAPED = ["a & b", r"a \\ b", r"\frac{a}{", "x^}", "{" * 300 + "x", r"\text", r"\dot{}^^"]
VALID = [
    r"\theta_2", r"x^{2}_{3}", r"\frac{1}{3} m \left(a^{2} + c^{2}\right)", r"\frac12",
    r"\sqrt[3]{x}", r"\sum\limits_{i=1}^{n} x_i", r"x'^2", r"\{1\}", r"\left. x \right|",
    r"\dot{\theta}_{2}^{2} c_{23}", r"\mathbf{I}^{1}", r"{}^{0}R_{1}", r"\int_0^\infty f",
    r"\text{a}^2", "^2", r"\big( x \big)", r"\sqrt[{]}]{x}",
]
TOKENS = ["x", "2", "^", "_", "'", "{", "}", r"\left(", r"\right)", r"\frac", r"\sqrt", "[",
          "]", "&", r"\\", r"\limits", r"\sum", r"\big", r"\text{a}", r"\hat", " ", "+", "."]


def _compile(folder: Path, formulas: list[str]) -> str:
    """pdflatex (halting at the first error) on one document of the sanitised formulas."""
    # \( \): an empty formula must not become $$ (display math) in the test's own document
    body = "\n\n".join(f"Case {n}: \\({sanitize_math(math)}\\) and {tex_text(f'${math}$')}"
                       for n, math in enumerate(formulas))
    (folder / "doc.tex").write_text(
        "\\documentclass{article}\\usepackage[T1]{fontenc}\\usepackage{lmodern}"
        "\\usepackage{amsmath,amssymb}\n\\begin{document}\n" + body
        + "\n\nEND-OF-CASES\n\\end{document}\n", encoding="utf-8")
    run = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error",
                          "-no-shell-escape", "doc.tex"], cwd=folder, capture_output=True,
                         text=True, stdin=subprocess.DEVNULL, timeout=120)
    assert run.returncode == 0, [line for line in run.stdout.splitlines() if line.startswith("!")]
    return subprocess.run(["pdftotext", str(folder / "doc.pdf"), "-"], capture_output=True,
                          text=True, check=True).stdout


def test_valid_math_is_unchanged():
    for math in VALID:
        assert math_typesets(math), math
        assert sanitize_math(math) == math


@pytest.mark.parametrize("math", REJECTED)
def test_rejected_math_is_shown_whole_as_text(math):
    assert not math_typesets(math)
    safe = sanitize_math(math)
    assert safe.startswith(r"\text{") and safe.endswith("}") and "^^" not in safe


def test_rejected_math_in_html_is_its_text():
    html = html_text("$x^2^3$ and $<b>x_1_2$", inline_mathml)
    assert "<mtext>x^2^3</mtext>" in html and "<mtext>&lt;b&gt;x_1_2</mtext>" in html


@needs_pdflatex
def test_rejected_and_valid_math_compile_with_halt_on_error(tmp_path):
    formulas = REJECTED + ESCAPED + VALID
    text = _compile(tmp_path, formulas)
    assert "END-OF-CASES" in text and f"Case {len(formulas) - 1}" in text
    assert "x_1_2" in text         # the rejected formula is shown as what the file wrote


@needs_pdflatex
@settings(max_examples=4, deadline=None)
@given(st.lists(st.lists(st.sampled_from(TOKENS), max_size=10).map("".join),
                min_size=30, max_size=30))
def test_random_structures_compile_with_halt_on_error(tmp_path_factory, formulas):
    text = _compile(tmp_path_factory.mktemp("tex"), formulas)
    assert "END-OF-CASES" in text


# -- the command -------------------------------------------------------------------------
def _app() -> typer.Typer:
    return app_with(register)


@pytest.mark.skipif(not (shutil.which("latexmk") or shutil.which("pdflatex"))
                    or not shutil.which("pdftotext"), reason="needs TeX and pdftotext")
def test_a_mistyped_statement_does_not_stop_the_set_pdf(tmp_path):
    source = tmp_path / "src"
    source.mkdir()
    (source / "u05-e01.yaml").write_text((EXERCISES / "u05-e01.yaml").read_text(
        encoding="utf-8"), encoding="utf-8")
    (source / "bad.yaml").write_text(r'''id: bad
number: 2
kind: concept
title: {es: "Mal escrito", en: "Mistyped"}
statement:
  es: 'Sea $x^2^3$, $x_1_2$, $\left(a$, $\frac{1}$, $\sqrt$, $x^$ y $a & b \\ c$.'
  en: 'Let $x^2^3$.'
answer: {es: "Nada.", en: "Nothing."}
''', encoding="utf-8")
    out = tmp_path / "set.pdf"
    result = CliRunner().invoke(_app(), ["render", str(source), "--format", "pdf",
                                         "-o", str(out)])
    assert result.exit_code == 0, result.output
    text = subprocess.run(["pdftotext", str(out), "-"], capture_output=True, text=True,
                          check=True).stdout
    assert "¿Qué son las ecuaciones dinámicas" in text
    assert "Mal escrito" in text and "x_1_2" in text
