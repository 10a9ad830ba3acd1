"""The pure-Python splitter of the class's PDF: each range reads back (poppler, an independent
reader) with exactly its pages' text, carries its fonts once and only its own figures; a PDF
of another form is refused, and the sheets then split with poppler to the same text."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path
from types import SimpleNamespace

import pytest

from robodyn.templates.class_sheets import _split
from robodyn.templates.pdf_split import PdfPages, UnsupportedPdf

pytestmark = pytest.mark.skipif(not all(shutil.which(t) for t in ("pdflatex", "pdftotext", "pdfinfo", "pdffonts")),
                                reason="needs pdflatex and poppler (pdftotext, pdfinfo, pdffonts)")

PAGES = ["Alpha page one", "Beta page two", "Gamma page three", "Delta page four", "Epsilon page five"]


def _figure(path: Path, text: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figure = plt.figure(figsize=(2, 1))
    figure.text(0.2, 0.5, text)
    figure.savefig(path, metadata={"CreationDate": None})
    plt.close(figure)


def _typeset(folder: Path, classic: bool) -> Path:
    _figure(folder / "fig-a.pdf", "$x_1$ FigureA")
    _figure(folder / "fig-b.pdf", "$y_2$ FigureB")
    body = []
    for number, text in enumerate(PAGES, start=1):
        figure = {2: "fig-a.pdf", 4: "fig-b.pdf"}.get(number)
        body.append(f"\\typeout{{ROBODYN-SHEET:{number - 1}:\\the\\value{{page}}}}{text} $\\alpha^{number}$"
                    + (f"\n\n\\includegraphics{{{figure}}}" if figure else "") + "\n\\clearpage")
    source = folder / "class.tex"
    source.write_text(("\\pdfobjcompresslevel=0\n" if classic else "")
                      + "\\documentclass{article}\\usepackage{graphicx}\\pagestyle{empty}\\begin{document}\n"
                      + "\n".join(body) + "\n\\end{document}\n", encoding="utf-8")
    subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", source.name], cwd=folder,
                   check=True, capture_output=True, timeout=120)
    return source.with_suffix(".pdf")


@pytest.fixture(scope="module")
def classic(tmp_path_factory) -> Path:
    return _typeset(tmp_path_factory.mktemp("classic"), classic=True)


def _poppler(tool: str, path: Path, *args: str) -> str:
    result = subprocess.run([tool, *args, str(path), "-"] if tool == "pdftotext" else [tool, *args, str(path)],
                            check=True, capture_output=True, text=True)
    assert result.stderr == "", result.stderr          # poppler reads it without a complaint
    return result.stdout


@pytest.mark.parametrize("first, last", [(1, 1), (2, 3), (4, 5), (1, 5), (3, 3)])
def test_each_range_reads_back_with_exactly_its_pages(classic, tmp_path, first, last):
    piece = tmp_path / "piece.pdf"
    piece.write_bytes(PdfPages(classic.read_bytes()).extract(first, last))
    assert f"Pages:           {last - first + 1}\n" in _poppler("pdfinfo", piece)
    text = _poppler("pdftotext", piece)
    assert text == _poppler("pdftotext", classic, "-f", str(first), "-l", str(last))
    for number, words in enumerate(PAGES, start=1):
        assert (words in text) == (first <= number <= last)
    again = PdfPages(piece.read_bytes())               # a well-formed tree: each page's parent is it
    parents = {re.search(rb"/Parent (\d+) 0 R", again.heads[page]).group(1) for page in again.pages}
    assert len(again.pages) == last - first + 1 and len(parents) == 1
    assert b"/Count %d" % len(again.pages) in again.heads[int(parents.pop())]
    assert ("FigureA" in text) == (first <= 2 <= last) and ("FigureB" in text) == (first <= 4 <= last)


def test_fonts_are_copied_once_and_a_range_without_a_figure_carries_none(classic, tmp_path):
    document = PdfPages(classic.read_bytes())
    both = tmp_path / "both.pdf"
    both.write_bytes(document.extract(1, 3))
    fonts = [line.split()[0] for line in _poppler("pdffonts", both).splitlines()[2:]]
    assert fonts and len(fonts) == len(set(fonts))     # a font used on 3 pages is there once
    plain, with_figure = document.extract(1, 1), document.extract(2, 2)
    assert b"FigureA" not in plain and len(plain) < len(with_figure)
    assert b"/PTEX.FileName (./fig-b.pdf)" not in with_figure and b"/PTEX.FileName (./fig-a.pdf)" in with_figure


def test_a_pdf_of_another_form_is_refused(tmp_path, classic):
    compressed = _typeset(tmp_path, classic=False)       # pdfTeX's default: object streams
    with pytest.raises(UnsupportedPdf):
        PdfPages(compressed.read_bytes())
    with pytest.raises(UnsupportedPdf):
        PdfPages(classic.read_bytes()[:-200])           # truncated
    with pytest.raises(ValueError):
        PdfPages(classic.read_bytes()).extract(4, 6)


@pytest.mark.skipif(not (shutil.which("pdfseparate") and shutil.which("pdfunite")), reason="needs poppler")
def test_the_sheets_split_the_same_either_way(tmp_path, classic):
    """The class's split: by the page marks in the log, each student their page; a PDF the
    splitter refuses goes through poppler with the same text."""
    compressed = _typeset(tmp_path, classic=False)
    variants = SimpleNamespace(sheets=[SimpleNamespace(student=SimpleNamespace(id=f"S{n}")) for n in range(5)])
    texts = {}
    for name, pdf in (("classic", classic), ("poppler", compressed)):
        out, work = tmp_path / f"out-{name}", tmp_path / f"work-{name}"
        out.mkdir()
        work.mkdir()
        written = _split(pdf, pdf.with_suffix(".log"), variants, out, set(), work)
        assert [p.name for p in written] == [f"S{n}.pdf" for n in range(5)]
        texts[name] = [_poppler("pdftotext", p) for p in written]
    assert texts["classic"] == texts["poppler"]
    assert all(PAGES[n] in texts["classic"][n] for n in range(5))
