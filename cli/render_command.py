"""``robodyn render PATH...``: exercise files and folders -> one solution document."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated, List, Optional

import typer

from robodyn.cli.common import (DEFAULT_TIMEOUT, Language, NoCache, Timeout, complete_exercise_path,
                                exit_on_error)
from robodyn.solvers.errors import OutputError
from robodyn.solvers.output_files import check_output_path, write_atomic
from robodyn.solvers.time_limit import command_time_limit, stage

__all__ = ["register", "collect_exercise_files", "protected_inputs", "planned_documents",
           "SUFFIX_FORMATS"]

# the format a file's suffix asks for, when several -o are given
SUFFIX_FORMATS = {".md": "md", ".tex": "tex", ".pdf": "pdf", ".html": "html", ".htm": "html",
                  ".txt": "text"}
LANGUAGES = tuple(language.value for language in Language)

_HELP = """Solve exercise files (and every exercise *.yaml in the folders given, searched
recursively, as check searches folders) and write ONE document: title, table of contents, then per exercise "Ejercicio N", its statement and
"Solución N" with the worked steps, ordered by exercise number.

md, tex and html go to stdout unless -o is given; with -o the file is written (figures
next to it; `--format tex -o DIR/set.tex` makes a folder where `latexmk -pdf set.tex`
compiles). pdf needs a TeX installation and writes -o, by default `<first folder or
file name>.pdf` in the current folder. Answer files (top-level `student`) are skipped.
--timeout bounds the whole command: past it, one message names the stage that was running
(loading, solving, rendering, compiling the PDF) and the exit code is 3.

Several documents from one solve: give -o once per document, each file's suffix saying
its format (.md, .tex, .pdf, .html, .txt), and no --format; `--lang es,en` writes each in
both languages, every -o then naming the language with `{lang}` (and --title given once per
language, in the same order). A .pdf beside a .tex of the same language is compiled from it."""


def collect_exercise_files(paths: list[Path]) -> list[Path]:
    """The exercise files named or contained in ``paths`` (folders searched recursively, as
    ``check`` searches them; answer files skipped)."""
    from robodyn.solvers.exercise.loader import exercise_files

    files = exercise_files(paths, recursive=True, hint="give exercise files or folders of them")
    if not files:
        raise OutputError("no exercise files found in " + ", ".join(map(str, paths)))
    return files


def protected_inputs(paths: list[Path], files: list[Path]) -> list[Path]:
    """Files an output must never replace: the exercise files, everything named on the
    command line, and every YAML or CSV file in the folders given (answer files included)."""
    from robodyn.solvers.exercise.files import find_files

    folders = [path for path in paths if path.is_dir()]
    neighbours = find_files(folders, suffixes=(".yaml", ".yml", ".csv"), recursive=True) if folders else []
    return [*files, *(path for path in paths if not path.is_dir()), *neighbours]


def _languages(text: str) -> list[str]:
    names = list(dict.fromkeys(part.strip() for part in text.split(",") if part.strip()))
    unknown = [name for name in names if name not in LANGUAGES]
    if not names or unknown:
        raise OutputError(f"unknown language {', '.join(unknown) or repr(text)} for --lang: "
                          f"choose {' or '.join(LANGUAGES)}, or several: --lang es,en")
    return names


def _titles(titles: list[str], languages: list[str]) -> dict[str, str | None]:
    if not titles:
        return dict.fromkeys(languages)
    if len(titles) == 1:
        return dict.fromkeys(languages, titles[0])
    if len(titles) != len(languages):
        raise OutputError(f"{len(titles)} --title for {len(languages)} languages: give one "
                          "title, or one per language in the order of --lang")
    return dict(zip(languages, titles))


def planned_documents(fmt: str | None, outputs: list[Path], languages: list[str]
                      ) -> list[tuple[str, str, Path | None]]:
    """``(language, format, path or None for stdout)`` of every document to write, in order.

    One ``-o`` (or none) keeps ``--format`` (md by default); several take their formats
    from their suffixes. With several languages every path must contain ``{lang}``."""
    if len(outputs) <= 1:
        targets = [(fmt or "md", outputs[0] if outputs else None)]
    else:
        if fmt is not None:
            raise OutputError("with several -o each file's suffix gives its format: leave out "
                              "--format")
        targets = []
        for path in outputs:
            if path.suffix.lower() not in SUFFIX_FORMATS:
                raise OutputError(f"-o {path}: with several -o each file's suffix gives its "
                                  f"format: end it in one of {', '.join(SUFFIX_FORMATS)}")
            targets.append((SUFFIX_FORMATS[path.suffix.lower()], path))
    if len(languages) > 1 and any(path is None or "{lang}" not in str(path) for _, path in targets):
        raise OutputError("with several languages every -o must name its language with "
                          "{lang} (-o out/set-{lang}.html)")
    documents = [(language, target_format,
                  Path(str(path).replace("{lang}", language)) if path is not None else None)
                 for language in languages for target_format, path in targets]
    paths = [path.resolve() for _, _, path in documents if path is not None]
    if len(set(paths)) != len(paths):
        raise OutputError("two documents would be written to the same file: give each -o "
                          "its own name")
    return documents


def _solve_all(files: list[Path], form: str = "auto", cache: bool = True):
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.solution_cache import cached_solve

    # load_exercise and cached_solve name their own stages ("loading <file>", "solving <id>")
    exercises = sorted((load_exercise(file) for file in files),
                       key=lambda e: (e.number is None, e.number or 0, str(e.id)))
    if not sys.stderr.isatty() or len(exercises) < 2:
        return [cached_solve(e, form=form, cache=cache) for e in exercises]
    from rich.markup import escape
    from rich.progress import Progress

    from robodyn.templates.feedback_text import printable

    solutions = []
    with Progress(transient=True) as progress:
        task = progress.add_task("solving", total=len(exercises))
        for exercise in exercises:
            # an id is text from the file: never rich markup (links, blinking, a crash)
            progress.update(task, description=f"solving {escape(printable(str(exercise.id)))}")
            solutions.append(cached_solve(exercise, form=form, cache=cache))
            progress.advance(task)
    return solutions


def register(app: typer.Typer) -> None:
    """Add the ``render`` command to ``app``."""

    @app.command("render", help=_HELP, short_help="Solve exercise files and folders and write one solution document (md, tex, pdf, html, text).")
    @exit_on_error
    def render(
        paths: Annotated[list[Path], typer.Argument(help="Exercise files and/or folders.",
                                                    autocompletion=complete_exercise_path)],
        fmt: Annotated[Optional[str], typer.Option("--format", "-f",
                                                   help="md (default) | tex | pdf | html | text (terminal); "
                                                   "with several -o, leave it out.")] = None,
        lang: Annotated[str, typer.Option("--lang", "-l", help="Language of the prose: es, en, "
                                          "or several (es,en) with {lang} in each -o.")] = "es",
        out: Annotated[Optional[List[Path]], typer.Option(
            "-o", "--output", help="Output file; repeat it for several documents from one solve, "
            "each suffix giving its format.")] = None,
        no_solutions: Annotated[bool, typer.Option(
            "--no-solutions", help="Problem sheet: statements only.")] = False,
        title: Annotated[Optional[List[str]], typer.Option(
            "--title", help="Document title; with several languages, once per language.")] = None,
        form: Annotated[str, typer.Option("--form", help="Robots' dynamic model: readable, cse "
                                          "(temporaries, then results) or auto (cse beyond 4 joints).")] = "auto",
        timeout: Timeout = DEFAULT_TIMEOUT,
        no_cache: NoCache = False,
    ) -> None:
        from robodyn.templates.rendering import FORMATS

        if fmt is not None and fmt not in FORMATS:
            raise OutputError(f"unknown format {fmt!r}: choose one of {', '.join(FORMATS)}")
        from robodyn.solvers.robots.solver import FORMS
        if form not in FORMS:
            raise OutputError(f"unknown form {form!r}: choose one of {', '.join(FORMS)}")
        languages = _languages(lang)
        titles = _titles(list(title or []), languages)
        with command_time_limit(timeout):
            files = collect_exercise_files(paths)
            documents = planned_documents(fmt, list(out or []), languages)
            if len(documents) == 1 and documents[0][1] == "pdf" and documents[0][2] is None:
                default = Path.cwd() / f"{paths[0].resolve().stem or 'robodyn'}.pdf"
                documents = [(documents[0][0], "pdf", default)]
            inputs = protected_inputs(paths, files)
            for _, _, path in documents:
                if path is not None:
                    check_output_path(path, protect=inputs)
            solutions = _solve_all(files, form, cache=not no_cache)   # once for every document
            written = _render_all(solutions, documents, titles, not no_solutions, inputs)
        for result, (_, _, path) in zip(written, documents):
            if path is None:
                typer.echo(result, nl=False)
            else:
                typer.echo(f"wrote {result}", err=True)


def _render_all(solutions, documents, titles, with_solutions: bool, inputs) -> list:
    """Render every planned document from the same solutions; a PDF whose language also has
    a .tex document is compiled from that one (rendered once, not twice)."""
    from robodyn.templates.pdf import check_typesettable, pdf_of_tex_document
    from robodyn.templates.rendering import render_document

    tex_of = {language: path for language, fmt, path in documents if fmt == "tex" and path is not None}
    # the .tex first, so that its PDF can reuse it whatever the order of the -o
    order = sorted(range(len(documents)), key=lambda k: documents[k][1] == "pdf")
    written: list = [None] * len(documents)
    for k in order:
        language, fmt, path = documents[k]
        with stage(f"rendering {fmt}"):
            if fmt == "pdf" and language in tex_of:
                check_typesettable(solutions, language, titles[language])
                with stage("compiling the PDF"):
                    pdf = pdf_of_tex_document(tex_of[language])
                written[k] = write_atomic(path, pdf, protect=inputs)
            else:
                written[k] = render_document(solutions, fmt, language, title=titles[language],
                                             with_solutions=with_solutions, out=path,
                                             protect=inputs)
    return written
