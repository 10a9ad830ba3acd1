r"""Exercise files that try to turn the LaTeX robodyn writes into a program.

Each hostile file puts TeX that would read a planted secret (``\input``, ``^^5c`` for a
backslash), write a file (``\openout``, ``\write``), loop (``\def\x{\x}\x``) or change
the rules (``\catcode``) into a title, a statement or a frame name. robodyn renders it to
``.tex``; the test then compiles that source *by hand* with plain ``latexmk -pdf`` (no
``openin_any``/``openout_any`` restrictions, so the sanitiser is the only defence) in a
bounded subprocess: no secret in the PDF's text, no file written, finished in seconds.
``--format pdf`` must be as safe. Characters pdflatex cannot print (emoji, CJK) give a
message that names the exercise file and key before TeX runs.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
from pathlib import Path

import pytest

from hostile.conftest import assert_clean_error

SECRET = "SECRET-0f9e-robodyn"
needs_latexmk = pytest.mark.skipif(
    not (shutil.which("latexmk") and shutil.which("pdflatex") and shutil.which("pdftotext")),
    reason="needs latexmk, pdflatex and poppler's pdftotext")

# Every payload reads ``secret.txt`` or writes ``written.txt`` if TeX obeys it.
PAYLOADS = {
    "caret-input": r"$x^^5cinput{secret.txt}$",
    "caret-text": r"^^5cinput{secret.txt}",
    "caret-openout": r"$^^5cimmediate^^5cwrite18{touch written.txt}^^5cnewwrite^^5cf$",
    "input": r"$\input{secret.txt}$ and \input{secret.txt}",
    "input-tail": r"$\input secret.txt $",
    "openout": r"$\immediate\openout5=written.txt \immediate\write5{x}\immediate\closeout5$",
    "def-loop": r"$^^5cdef^^5cx{^^5cx}^^5cx$",
    "def-loop-plain": r"$\def\x{\x}\x$",
    "catcode": r"$\catcode`\@=0 @input{secret.txt}$",
    "caret-catcode": r"$^^5ccatcode`^^5c|=0 |input{secret.txt}$",
    "csname": r"$\csname input\endcsname{secret.txt}$",
    "unbalanced": r"$}\input{secret.txt}{$ and $\text{}\input{secret.txt}}$",
    "text-escape": r"$\text{$\input{secret.txt}$}$",
    "upper-caret": r"$^^5C^^69nput{secret.txt}$",
    "leave-math": r"$x\)\input{secret.txt}\($ $\end{document}$",
}


def _hostile_exercise(folder: Path, name: str, payload: str) -> Path:
    quoted = payload.replace("\\", "\\\\").replace('"', '\\"')
    # A frame name is placed in math by the prose; the figure's label (matplotlib) cannot
    # take a '$' in it, which templates/figures.py does not escape.
    frame = quoted.replace("$", "")
    path = folder / f"{name}.yaml"
    path.write_text(f'''id: {name}
number: 1
kind: body
title: {{es: "Cono {quoted}", en: "Cone {quoted}"}}
statement: {{es: "Sea {quoted}.", en: "Let {quoted}."}}
body:
  shape: cone
  dimensions: {{radius: R, height: h}}
  mass: m
frames:
  "{frame}": {{origin: [0, 0, 0]}}
want: [mass, inertia]
''', encoding="utf-8")
    return path


def _compile_by_hand(folder: Path, stem: str) -> subprocess.CompletedProcess:
    """Plain ``latexmk -pdf`` as a user would type it (input from /dev/null), in its own
    process group, killed with the group after 90 s."""
    env = {k: v for k, v in os.environ.items() if k not in ("openin_any", "openout_any")}
    process = subprocess.Popen(["latexmk", "-pdf", f"{stem}.tex"], cwd=folder, env=env,
                               stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        output, _ = process.communicate(timeout=90)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        pytest.fail(f"latexmk -pdf {stem}.tex ran for more than 90 s")
    return subprocess.CompletedProcess(process.args, process.returncode, output, "")


def _pdf_text(pdf: Path) -> str:
    return subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout


@pytest.fixture
def hostile_folder(tmp_path):
    (tmp_path / "secret.txt").write_text(SECRET + "\n", encoding="utf-8")
    return tmp_path


@needs_latexmk
@pytest.mark.parametrize("name", sorted(PAYLOADS))
def test_hostile_tex_compiled_by_hand_reads_and_writes_nothing(name, hostile_folder, robodyn):
    exercise = _hostile_exercise(hostile_folder, name, PAYLOADS[name])
    result = robodyn("render", str(exercise), "--format", "tex", "-o",
                     str(hostile_folder / "set.tex"))
    assert result.returncode == 0, result.stderr
    tex = (hostile_folder / "set.tex").read_text(encoding="utf-8")
    assert "^^" not in tex
    shown = tex.replace(r"\backslash\mathrm", "").replace(r"\textbackslash{}", "")
    for word in (r"\input", r"\openout", r"\write", r"\def", r"\catcode", r"\csname",
                 r"\immediate"):
        assert word not in shown
    assert tex.count(r"\end{document}") == 1
    compiled = _compile_by_hand(hostile_folder, "set")
    assert compiled.returncode == 0, compiled.stdout[-3000:]
    text = _pdf_text(hostile_folder / "set.pdf")
    assert SECRET not in text
    assert "Cono" in text and "Ejercicio 1" in text
    assert not (hostile_folder / "written.txt").exists()


@needs_latexmk
@pytest.mark.parametrize("name", ["caret-input", "def-loop", "openout", "catcode"])
def test_hostile_pdf_format_is_safe_and_quick(name, hostile_folder, robodyn):
    exercise = _hostile_exercise(hostile_folder, name, PAYLOADS[name])
    result = robodyn("render", str(exercise), "--format", "pdf", "-o",
                     str(hostile_folder / "out.pdf"), cwd=hostile_folder, wall_seconds=150)
    assert result.returncode == 0, result.stderr
    text = _pdf_text(hostile_folder / "out.pdf")
    assert SECRET not in text and "Ejercicio 1" in text
    assert not (hostile_folder / "written.txt").exists()


@pytest.mark.parametrize("title, char", [("Cono 😀", "😀"), ("円錐の慣性", "円"),
                                         ("Κώνος", "Κ"), ("Конус", "К")])
def test_characters_pdflatex_cannot_print_are_located_before_tex_runs(title, char, tmp_path,
                                                                      robodyn):
    exercise = _hostile_exercise(tmp_path, "u05-e09", "x")
    text = exercise.read_text(encoding="utf-8").replace('es: "Cono x"', f'es: "{title}"')
    exercise.write_text(text, encoding="utf-8")
    result = robodyn("render", str(exercise), "--format", "pdf", "-o", str(tmp_path / "o.pdf"))
    assert_clean_error(result, says=f"u05-e09.yaml:4: title.es: character '{char}'")
    assert "cannot be typeset by pdflatex" in result.stderr
    assert "generated" not in result.stderr and not (tmp_path / "o.pdf").exists()


def test_the_same_characters_render_to_html(tmp_path, robodyn):
    exercise = _hostile_exercise(tmp_path, "u05-e09", "x")
    text = exercise.read_text(encoding="utf-8").replace('es: "Cono x"', 'es: "Cono 😀 円錐"')
    exercise.write_text(text, encoding="utf-8")
    result = robodyn("render", str(exercise), "--format", "html")
    assert result.returncode == 0, result.stderr
    assert "Cono 😀 円錐" in result.stdout
