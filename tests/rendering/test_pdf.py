"""PDF output: the Unit 05 set compiles, headings come in order, nothing runs off the page."""

import re
import shutil
import subprocess
import uuid
from pathlib import Path

import pytest

from support.render_fixtures import concept_solution
from robodyn.solvers.errors import OutputError, TimeLimitError
from robodyn.solvers.time_limit import command_time_limit, stage
from robodyn.templates import pdf as pdf_module
from robodyn.templates.pdf import compile_pdf, overfull_boxes
from robodyn.templates.rendering import render_document

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
needs_tex = pytest.mark.skipif(pdf_module.tex_engine() is None or not shutil.which("pdftotext"),
                               reason="no TeX engine or pdftotext installed")


def _pdf_text(path: Path) -> str:
    return subprocess.run(["pdftotext", str(path), "-"], capture_output=True, text=True,
                          check=True).stdout


@needs_tex
def test_unit05_set_compiles_with_headings_in_order_and_no_overfull_boxes(tmp_path):
    from robodyn.solvers.exercise.loader import is_exercise_file, load_exercise
    from robodyn.solvers.solve import solve

    exercises = sorted((load_exercise(p) for p in EXERCISES.glob("*.yaml") if is_exercise_file(p)),
                       key=lambda e: e.number)
    solutions = [solve(e) for e in exercises]
    source = render_document(solutions, "tex", "es", out=tmp_path / "set.tex")
    pdf = compile_pdf(Path(source))
    text = _pdf_text(pdf)
    body = text[text.index("Solución 1") - 200:]      # after the table of contents
    positions = []
    for exercise in exercises:
        for word in ("Ejercicio", "Solución"):
            match = re.search(rf"{word} {exercise.number}\b", body[positions[-1] if positions else 0:])
            assert match, f"{word} {exercise.number} missing or out of order"
            positions.append((positions[-1] if positions else 0) + match.start())
    widths = overfull_boxes((tmp_path / "set.log").read_text(encoding="utf-8", errors="replace"))
    assert all(width <= 10 for width in widths), widths


@needs_tex
def test_hostile_title_is_printed_not_executed_in_the_pdf(tmp_path):
    title = r"\input{/etc/passwd} 100% & <script>alert(1)</script>"
    out = render_document([concept_solution(title)], "pdf", "es", title=title,
                          out=tmp_path / "hostile.pdf")
    text = _pdf_text(Path(out))
    # Spanish typography (babel) puts a thin space before "%"
    assert re.search(r"\\input\{/etc/passwd\} 100 ?% &", text)
    assert "<script>alert(1)</script>" in text
    assert "root:" not in text


def test_missing_tex_engine_names_the_install_command(tmp_path, monkeypatch):
    monkeypatch.setattr(pdf_module.shutil, "which", lambda name: None)
    source = tmp_path / "a.tex"
    source.write_text("\\documentclass{article}\\begin{document}x\\end{document}\n")
    with pytest.raises(OutputError, match="apt-get install texlive"):
        compile_pdf(source)


@needs_tex
def test_latex_error_shows_the_failing_source_lines(tmp_path):
    source = tmp_path / "broken.tex"
    source.write_text("\\documentclass{article}\n\\begin{document}\nline three\n"
                      "$\\undefinedmacro$\nline five\n\\end{document}\n")
    with pytest.raises(OutputError) as error:
        compile_pdf(source)
    message = str(error.value)
    assert "line 4" in message and "Undefined control sequence" in message
    assert ">    4 | $\\undefinedmacro$" in message
    assert "This is pdfTeX" not in message      # not the whole log


def _processes_mentioning(word: str) -> list[str]:
    found = []
    for entry in Path("/proc").iterdir():
        try:
            command = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if word in command:
            found.append(command)
    return found


@needs_tex
def test_a_tex_run_past_its_limit_is_stopped_with_its_whole_process_group(tmp_path):
    stem = f"loop-{uuid.uuid4().hex[:12]}"
    source = tmp_path / f"{stem}.tex"
    source.write_text("\\documentclass{article}\\begin{document}\\def\\x{\\x}\\x\\end{document}\n")
    with pytest.raises(OutputError, match="the TeX run exceeded its limit of 3 s"):
        compile_pdf(source, time_limit=3)
    assert _processes_mentioning(stem) == []     # neither latexmk nor its pdflatex survives


def test_tex_runs_without_shell_escape_and_with_paranoid_file_access(monkeypatch):
    monkeypatch.setattr(pdf_module.shutil, "which", lambda name: f"/usr/bin/{name}")
    assert {"-no-shell-escape", "-interaction=nonstopmode", "-halt-on-error"} \
        <= set(pdf_module.tex_engine())
    environment = pdf_module._environment()
    assert environment["openin_any"] == "p" and environment["openout_any"] == "p"


@needs_tex
def test_a_command_timeout_during_tex_kills_the_tex_process_group(tmp_path):
    stem = f"loop-{uuid.uuid4().hex[:12]}"
    source = tmp_path / f"{stem}.tex"
    source.write_text("\\documentclass{article}\\begin{document}\\def\\x{\\x}\\x\\end{document}\n")
    with pytest.raises(TimeLimitError, match="reached while compiling the PDF"):
        with command_time_limit(2):
            with stage("compiling the PDF"):
                compile_pdf(source)
    assert _processes_mentioning(stem) == []
