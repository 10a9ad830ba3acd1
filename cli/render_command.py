"""``robodyn render PATH...``: exercise files and folders -> one solution document."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

from robodyn.cli.common import (DEFAULT_TIMEOUT, Language, NoCache, Timeout, complete_exercise_path,
                                exit_on_error)
from robodyn.solvers.errors import OutputError
from robodyn.solvers.output_files import check_output_path
from robodyn.solvers.time_limit import command_time_limit, stage

__all__ = ["register", "collect_exercise_files", "protected_inputs"]

_HELP = """Solve exercise files (and every exercise *.yaml in the folders given, searched
recursively, as check searches folders) and write ONE document: title, table of contents, then per exercise "Ejercicio N", its statement and
"Solución N" with the worked steps, ordered by exercise number.

md, tex and html go to stdout unless -o is given; with -o the file is written (figures
next to it; `--format tex -o DIR/set.tex` makes a folder where `latexmk -pdf set.tex`
compiles). pdf needs a TeX installation and writes -o, by default `<first folder or
file name>.pdf` in the current folder. Answer files (top-level `student`) are skipped.
--timeout bounds the whole command: past it, one message names the stage that was running
(loading, solving, rendering, compiling the PDF) and the exit code is 3."""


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

    @app.command("render", help=_HELP)
    @exit_on_error
    def render(
        paths: Annotated[list[Path], typer.Argument(help="Exercise files and/or folders.",
                                                    autocompletion=complete_exercise_path)],
        fmt: Annotated[str, typer.Option("--format", "-f",
                                         help="md | tex | pdf | html (text: terminal).")] = "md",
        lang: Annotated[Language, typer.Option("--lang", "-l", help="Language of the prose.")] = Language.es,
        out: Annotated[Optional[Path], typer.Option("-o", "--output",
                                                    help="Output file.")] = None,
        no_solutions: Annotated[bool, typer.Option(
            "--no-solutions", help="Problem sheet: statements only.")] = False,
        title: Annotated[Optional[str], typer.Option("--title", help="Document title.")] = None,
        form: Annotated[str, typer.Option("--form", help="Robots' dynamic model: readable, cse "
                                          "(temporaries, then results) or auto (cse beyond 4 joints).")] = "auto",
        timeout: Timeout = DEFAULT_TIMEOUT,
        no_cache: NoCache = False,
    ) -> None:
        from robodyn.templates.rendering import FORMATS, render_document

        if fmt not in FORMATS:
            raise OutputError(f"unknown format {fmt!r}: choose one of {', '.join(FORMATS)}")
        from robodyn.solvers.robots.solver import FORMS
        if form not in FORMS:
            raise OutputError(f"unknown form {form!r}: choose one of {', '.join(FORMS)}")
        with command_time_limit(timeout):
            files = collect_exercise_files(paths)
            if fmt == "pdf" and out is None:
                out = Path.cwd() / f"{paths[0].resolve().stem or 'robodyn'}.pdf"
            inputs = protected_inputs(paths, files)
            if out is not None:
                check_output_path(out, protect=inputs)
            solutions = _solve_all(files, form, cache=not no_cache)
            with stage(f"rendering {fmt}"):
                result = render_document(solutions, fmt, lang.value, title=title,
                                         with_solutions=not no_solutions, out=out, protect=inputs)
        if out is None:
            typer.echo(result, nl=False)
        else:
            typer.echo(f"wrote {result}", err=True)
