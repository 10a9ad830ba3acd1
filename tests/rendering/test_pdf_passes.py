"""pdflatex runs as few times as the references need: once with nothing to resolve, twice for
a table of contents (its .toc seeded, so the first pass already lays it out at full length),
and the page numbers it prints are the pages the sections are on."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from robodyn.templates.pdf import build_pdf

needs_tex = pytest.mark.skipif(not (shutil.which("pdflatex") and shutil.which("pdftotext")),
                               reason="no pdflatex or pdftotext installed")

_PREAMBLE = "\\documentclass{article}\n\\begin{document}\n"


def _pages(pdf: Path) -> list[str]:
    text = subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout
    return text.split("\f")


@needs_tex
def test_a_document_with_nothing_to_resolve_takes_one_pass(tmp_path):
    source = tmp_path / "plain.tex"
    source.write_text(_PREAMBLE + "Just text, $x^2$.\n\\end{document}\n")
    assert build_pdf(source).passes == 1
    assert "Just text" in _pages(source.with_suffix(".pdf"))[0]


@needs_tex
def test_contents_that_push_the_sections_down_take_two_passes_and_print_the_right_pages(tmp_path):
    # 45 entries fill the first page with contents, so every section moves one page down
    # between a pass without contents and one with them: the case latexmk needs three for
    sections = "".join(f"\\clearpage\n\\section*{{Part {k}}}\n\\addcontentsline{{toc}}{{section}}{{Part {k}}}\n"
                       f"Body of part {k}.\n" for k in range(1, 46))
    source = tmp_path / "long.tex"
    source.write_text(_PREAMBLE + "\\tableofcontents\n" + sections + "\\end{document}\n")
    assert build_pdf(source).passes == 2
    pages = _pages(source.with_suffix(".pdf"))
    contents = "\n".join(pages[:2])
    for k in (1, 20, 45):
        on_page = next(n for n, page in enumerate(pages, 1) if f"Body of part {k}." in page)
        assert re.search(rf"Part {k}\b[\s.]*{on_page}\b", contents), (k, on_page)


@needs_tex
def test_a_cross_reference_resolves_in_two_passes(tmp_path):
    source = tmp_path / "refs.tex"
    source.write_text(_PREAMBLE + "See equation~\\ref{eq:one}.\n"
                      "\\begin{equation}\\label{eq:one} a = b \\end{equation}\n\\end{document}\n")
    assert build_pdf(source).passes == 2
    text = _pages(source.with_suffix(".pdf"))[0]
    assert "See equation 1." in text and "??" not in text


@needs_tex
def test_an_entry_that_is_not_one_balanced_line_is_not_seeded_and_still_resolves(tmp_path):
    source = tmp_path / "odd.tex"
    source.write_text(_PREAMBLE + "\\tableofcontents\n\\section*{A}\n"
                      "\\addcontentsline{toc}{section}{A {b}\n c}\nText.\n\\end{document}\n")
    build = build_pdf(source)
    # from nothing: the first pass writes the contents, the second prints them (and, the
    # contents being short, moves no page, so nothing asks for a third)
    assert build.passes == 2
    assert re.search(r"Contents\s+Abc\s+1", _pages(build.path)[0])
