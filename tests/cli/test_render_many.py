"""`render` with several -o and --lang es,en: one solve, every document as a separate render
would write it, the PDF compiled from its .tex (vector figures, no TeX litter beside it)."""

import shutil
import subprocess
from pathlib import Path

import pytest
from typer.testing import CliRunner

import robodyn.solvers.solve as solve_module
from robodyn.cli.main import app
from robodyn.cli.render_command import planned_documents
from robodyn.solvers.errors import OutputError

UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
runner = CliRunner()


def test_several_outputs_take_their_formats_from_their_suffixes():
    documents = planned_documents(None, [Path("a.html"), Path("b/set.md"), Path("c.tex"), Path("d.PDF")], ["es"])
    assert [(lang, fmt, str(path)) for lang, fmt, path in documents] == [
        ("es", "html", "a.html"), ("es", "md", "b/set.md"), ("es", "tex", "c.tex"), ("es", "pdf", "d.PDF")]


def test_one_output_keeps_the_format_option():
    assert planned_documents("tex", [Path("notes.txt")], ["en"]) == [("en", "tex", Path("notes.txt"))]
    assert planned_documents(None, [], ["es"]) == [("es", "md", None)]


def test_each_language_fills_in_its_name():
    documents = planned_documents(None, [Path("out/set-{lang}.html"), Path("out/{lang}/set.md")], ["es", "en"])
    assert [str(path) for _, _, path in documents] == ["out/set-es.html", "out/es/set.md",
                                                      "out/set-en.html", "out/en/set.md"]


@pytest.mark.parametrize("fmt, outputs, languages, message", [
    ("html", [Path("a.html"), Path("b.md")], ["es"], "leave out --format"),
    (None, [Path("a.html"), Path("b.docx")], ["es"], "end it in one of"),
    (None, [Path("a.html"), Path("a.html")], ["es"], "the same file"),
    ("md", [Path("a.md")], ["es", "en"], "{lang}"),
    ("md", [], ["es", "en"], "{lang}"),
])
def test_plans_that_cannot_work_are_refused(fmt, outputs, languages, message):
    with pytest.raises(OutputError, match=message.replace("{", r"\{").replace("}", r"\}")):
        planned_documents(fmt, outputs, languages)


def test_bad_language_or_titles_are_one_message_and_exit_2(tmp_path):
    for args, message in ((["--lang", "es,fr"], "unknown language fr"),
                          (["--lang", "es,en", "--title", "a", "--title", "b", "--title", "c"], "3 --title for 2 languages")):
        result = runner.invoke(app, ["render", str(UNIT / "u05-e03.yaml"), *args,
                                     "-o", str(tmp_path / "x-{lang}.md")])
        assert result.exit_code == 2
        assert message in result.stderr and "Traceback" not in result.stderr


def test_one_process_solves_once_and_writes_what_separate_renders_write(tmp_path, monkeypatch):
    files = [str(UNIT / "u05-e03.yaml"), str(UNIT / "u05-e09.yaml")]   # a concept, a cone (figure)
    calls = []
    real_solve = solve_module.solve
    monkeypatch.setattr(solve_module, "solve", lambda exercise, **kw: calls.append(exercise.id) or real_solve(exercise, **kw))
    many = tmp_path / "many"
    result = runner.invoke(app, ["render", *files, "--lang", "es,en", "--title", "Uno", "--title", "One",
                                 "--no-cache", "-o", str(many / "set-{lang}.html"),
                                 "-o", str(many / "{lang}" / "set.md"), "-o", str(many / "{lang}-tex" / "set.tex")])
    assert result.exit_code == 0, result.output
    assert sorted(calls) == ["u05-e03", "u05-e09"]            # once each, for six documents
    for lang, title in (("es", "Uno"), ("en", "One")):
        for fmt, relative in (("html", f"set-{lang}.html"), ("md", f"{lang}/set.md"), ("tex", f"{lang}-tex/set.tex")):
            alone = tmp_path / "alone" / lang / relative
            single = runner.invoke(app, ["render", *files, "--format", fmt, "--lang", lang, "--title", title,
                                         "-o", str(alone)])
            assert single.exit_code == 0, single.output
            assert (many / relative).read_bytes() == alone.read_bytes(), relative
    assert (many / "es" / "set-u05-e09.svg").is_file() and (many / "en-tex" / "set-u05-e09.pdf").is_file()


@pytest.mark.skipif(not (shutil.which("pdflatex") and shutil.which("pdftotext") and shutil.which("pdfimages")),
                    reason="needs pdflatex and poppler's pdftotext and pdfimages")
def test_the_pdf_beside_a_tex_is_compiled_from_it_with_vector_figures(tmp_path):
    files = [str(UNIT / "u05-e03.yaml"), str(UNIT / "u05-e09.yaml")]
    result = runner.invoke(app, ["render", *files, "--lang", "en", "-o", str(tmp_path / "pdf" / "set.pdf"),
                                 "-o", str(tmp_path / "tex" / "set.tex")])
    assert result.exit_code == 0, result.output
    pdf = tmp_path / "pdf" / "set.pdf"
    text = subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True, check=True).stdout
    assert "Exercise 3." in text and "Solution 9" in text
    images = subprocess.run(["pdfimages", "-list", str(pdf)], capture_output=True, text=True, check=True).stdout
    assert len(images.strip().splitlines()) == 2           # the header only: no raster image
    assert sorted(p.name for p in (tmp_path / "tex").iterdir()) == ["set-u05-e09.pdf", "set.tex"]
