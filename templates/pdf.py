"""LaTeX source -> PDF with pdflatex, in the source's folder, in the fewest passes.

In: the path of a ``.tex`` file whose figures sit next to it. Out: the path of the PDF.

Passes: pdflatex runs until the files that one pass writes for the next (the table of
contents ``.toc``, ``.lof``, ``.lot``, ``.out`` and the labels of the ``.aux``) come out as
they went in, at most :data:`MAX_PASSES` times. A document with nothing to resolve takes one
pass. For a table of contents, the ``.toc`` is seeded before the first pass with the
entries the source adds (``\addcontentsline``, page 0): the first pass then lays the
contents out at their final length, so the pages it records are already right and the
second pass confirms them: two passes where latexmk, starting from nothing, needs three.
Errors are :class:`~robodyn.solvers.errors.OutputError`: no TeX engine (with the command to
install one), a TeX run past :data:`TEX_TIME_LIMIT`, or a LaTeX error shown as the failing
lines of the generated source with their line numbers (not the whole log).

TeX runs without shell escape, in non-stop mode that halts at the first error, with file
access restricted to the working folder (``openin_any=p``, ``openout_any=p``), in its own
process group: past its time limit, or when the command's ``--timeout`` interrupts it,
the whole group is killed, so no ``pdflatex`` outlives latexmk. This is defence in depth:
the source itself is safe to compile by hand (:mod:`robodyn.templates.tex_safety`).
:func:`check_typesettable` names the exercise file and key of a character pdflatex cannot
print (an emoji, CJK, Greek or Cyrillic text) before TeX runs.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from robodyn.solvers.errors import ExerciseError, OutputError
from robodyn.templates.tex_safety import untypeset_character

__all__ = ["compile_pdf", "build_pdf", "pdf_of_tex_document", "PdfBuild", "tex_engine", "overfull_boxes", "check_typesettable",
           "INSTALL_HINT", "TEX_TIME_LIMIT", "MAX_PASSES"]

INSTALL_HINT = ("install a TeX distribution: `apt-get install texlive-latex-base "
                "texlive-latex-recommended texlive-latex-extra texlive-lang-spanish latexmk "
                "lmodern` (Debian/Ubuntu), TeX Live (https://tug.org/texlive) or MiKTeX "
                "(https://miktex.org)")
# Seconds one TeX run may take (the 7-joint Panda's CSE document compiles in about 10 s).
TEX_TIME_LIMIT = 120
# pdflatex passes at most: a document whose references still move after that is left as is
MAX_PASSES = 4
_ERROR_LINE = re.compile(r"^l\.(\d+)", re.M)
_PASS_OUTPUTS = (".toc", ".lof", ".lot", ".out")    # written by one pass, read by the next
_AUX_REFERENCE = re.compile(r"^\\(?:newlabel|bibcite|contentsline|@writefile)\b.*$", re.M)
_FIGURE = re.compile(r"\\includegraphics(?:\[[^\]]*\])?\{([^{}]+)\}")
_CONTENTS_ENTRY = re.compile(r"^\\addcontentsline\{toc\}\{(\w+)\}\{(.*)\}[ \t]*$", re.M)


@dataclass(frozen=True)
class PdfBuild:
    """A compiled PDF and the number of pdflatex passes it took."""

    path: Path
    passes: int


def tex_engine() -> list[str] | None:
    """The command that builds a PDF here (pdflatex, run as often as the references need);
    None without it."""
    if shutil.which("pdflatex"):
        return ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape"]
    return None


def _environment() -> dict[str, str]:
    # Paranoid file access: TeX may read and write only below the working folder.
    return {**os.environ, "openin_any": "p", "openout_any": "p", "shell_escape": "f"}


def _failure(source: Path, log: str) -> OutputError:
    errors = [line for line in log.splitlines() if line.startswith("!")]
    message = errors[0][1:].strip() if errors else "LaTeX failed"
    match = _ERROR_LINE.search(log)
    lines = source.read_text(encoding="utf-8").splitlines()
    if match:
        number = int(match.group(1))
        first, last = max(1, number - 2), min(len(lines), number + 2)
        excerpt = "\n".join(f"{'>' if n == number else ' '}{n:5d} | {lines[n - 1]}"
                            for n in range(first, last + 1))
        return OutputError(f"LaTeX error in the generated {source.name}, line {number}: "
                           f"{message}\n{excerpt}")
    return OutputError(f"LaTeX error in the generated {source.name}: {message}")


def _run(command: list[str], source: Path, seconds: float) -> int:
    """Run TeX in its own process group; kill the whole group past ``seconds`` or when
    interrupted (a ``--timeout``, Ctrl-C). Returns the exit code."""
    process = subprocess.Popen(command + [source.name], cwd=source.parent, env=_environment(),
                               stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        return process.wait(timeout=seconds)
    except subprocess.TimeoutExpired:
        raise OutputError(f"the TeX run exceeded its limit of {seconds:g} s on "
                          f"{source.name} and was stopped") from None
    finally:
        if process.returncode is None:
            _kill_group(process)


def _kill_group(process: subprocess.Popen) -> None:
    """SIGKILL latexmk's process group and wait (briefly) until its members are gone."""
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    process.wait()
    deadline = time.monotonic() + 2.0
    while time.monotonic() < deadline:
        try:
            os.killpg(process.pid, 0)        # a member (pdflatex) is still being killed
        except (ProcessLookupError, PermissionError):
            return
        time.sleep(0.02)


def compile_pdf(source: Path, *, time_limit: float = TEX_TIME_LIMIT) -> Path:
    """Compile ``source`` in its folder; return the PDF's path. Each TeX run may take at
    most ``time_limit`` seconds."""
    return build_pdf(source, time_limit=time_limit).path


def build_pdf(source: Path, *, time_limit: float = TEX_TIME_LIMIT) -> PdfBuild:
    """:func:`compile_pdf`, telling also how many passes it took."""
    command = tex_engine()
    if command is None:
        raise OutputError(f"no TeX engine found (pdflatex); {INSTALL_HINT}")
    _seed_contents(source)
    before = _pass_state(source)
    passes = 0
    while passes < MAX_PASSES:
        passes += 1
        if _run(command, source, time_limit) != 0:
            log = source.with_suffix(".log")
            text = log.read_text(encoding="utf-8", errors="replace") if log.exists() else ""
            raise _failure(source, text)
        after = _pass_state(source)
        if after == before:     # nothing moved: the next pass would print the same
            break
        before = after
    pdf = source.with_suffix(".pdf")
    if not pdf.exists():
        raise OutputError(f"LaTeX produced no PDF for {source.name}")
    return PdfBuild(pdf, passes)


def pdf_of_tex_document(source: Path, *, time_limit: float = TEX_TIME_LIMIT) -> bytes:
    """The PDF of a LaTeX document robodyn wrote (``render --format tex -o``), compiled in a
    private copy of it and of the figures beside it that it includes, so the document's
    folder gets no .aux or .log and the document is rendered once for both outputs."""
    text = source.read_text(encoding="utf-8")
    with tempfile.TemporaryDirectory(prefix="robodyn-pdf-") as work:
        copy = Path(work) / "document.tex"
        copy.write_text(text, encoding="utf-8")
        for name in set(_FIGURE.findall(text)):
            figure = source.parent / name
            if Path(name).name == name and figure.is_file():   # only files beside it
                shutil.copyfile(figure, Path(work) / name)
        return compile_pdf(copy, time_limit=time_limit).read_bytes()


def _pass_state(source: Path) -> tuple:
    """What a pass hands to the next: the contents files and the references of the .aux."""
    def text(suffix: str) -> str | None:
        path = source.with_suffix(suffix)
        return path.read_text(encoding="utf-8", errors="replace") if path.exists() else None

    aux = text(".aux")
    references = tuple(_AUX_REFERENCE.findall(aux)) if aux else ()
    return (references, *(text(suffix) for suffix in _PASS_OUTPUTS))


def _seed_contents(source: Path) -> None:
    """Write the ``.toc`` the first pass reads: every ``\\addcontentsline{toc}`` entry of
    the source on page 0, so the contents take their final room at once. Nothing is
    written when a ``.toc`` exists, the source has no entries, or an entry is not one
    balanced line (then the passes start from nothing, as latexmk does)."""
    toc = source.with_suffix(".toc")
    if toc.exists():
        return
    entries = _CONTENTS_ENTRY.findall(source.read_text(encoding="utf-8"))
    if not entries or not all(_balanced(text) for _, text in entries):
        return
    toc.write_text("".join(f"\\contentsline {{{level}}}{{{text}}}{{0}}{{}}%\n"
                           for level, text in entries), encoding="utf-8")


def _balanced(text: str) -> bool:
    """Whether the braces of ``text`` (escaped ones, ``\\{``, aside) pair up."""
    depth = 0
    for char in re.sub(r"\\\\|\\[{}]", "", text):
        depth += {"{": 1, "}": -1}.get(char, 0)
        if depth < 0:
            return False
    return depth == 0


def _texts(exercise, lang: str):
    """``(key, text)`` of everything an exercise file puts into the document."""
    def chosen(text, name):
        used = lang if (text.es if lang == "es" else text.en) is not None else (
            "en" if lang == "es" else "es")
        return f"{name}.{used}", text.get(lang)
    yield chosen(exercise.title, "title")
    yield chosen(exercise.statement, "statement")
    if getattr(exercise, "figure", None) is not None and exercise.figure.caption is not None:
        yield chosen(exercise.figure.caption, "figure.caption")
    answer = getattr(exercise.problem, "answer", None)
    if answer is not None:
        yield chosen(answer, "answer")
    for frame in getattr(exercise.problem, "frames", ()):
        yield f"frames.{frame.name}", frame.name


def _line_of(source, char: str) -> int | None:
    try:
        lines = Path(source).read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError, TypeError):
        return None
    return next((number for number, line in enumerate(lines, 1) if char in line), None)


def check_typesettable(solutions, lang: str, title: str | None = None) -> None:
    """Raise an :class:`ExerciseError` naming the file, line and key of the first character
    pdflatex cannot print (emoji, CJK, Greek or Cyrillic text), before TeX runs."""
    hint = "remove it, or render the document as html or md, which print any character"
    if title is not None and (char := untypeset_character(title)) is not None:
        raise ExerciseError("--title", f"character {char!r} (U+{ord(char):04X}) cannot be "
                            "typeset by pdflatex", file="the command line", hint=hint)
    for solution in solutions:
        exercise = solution.exercise
        for key, text in _texts(exercise, lang):
            char = untypeset_character(text or "")
            if char is not None:
                source = exercise.source
                raise ExerciseError(key, f"character {char!r} (U+{ord(char):04X}) cannot be "
                                    "typeset by pdflatex",
                                    file=Path(source).name if source else str(exercise.id),
                                    line=_line_of(source, char), hint=hint)


def overfull_boxes(log_text: str) -> list[float]:
    """The widths (pt) of the ``Overfull \\hbox (X pt too wide)`` warnings of a LaTeX log."""
    return [float(x) for x in re.findall(r"Overfull \\hbox \((\d+(?:\.\d+)?)pt too wide\)", log_text)]
