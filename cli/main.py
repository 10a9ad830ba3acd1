"""The ``robodyn`` command: solve, validate, render, check.

Commands are thin: parse options, call the library, print, exit. A bad input file gives
one located message on stderr and exit code 2 (see :mod:`robodyn.cli.common`).
"""

from __future__ import annotations

import json
import signal
from enum import Enum
from pathlib import Path
from typing import Annotated, List

import typer

from robodyn.solvers.errors import RobodynError
from robodyn.solvers.time_limit import command_time_limit, stage

from .common import (DEFAULT_TIMEOUT, USAGE_ERROR, Language, NoCache, Timeout, complete_exercise_path,
                     exit_on_error)

app = typer.Typer(
    name="robodyn",
    help="Solve robot kinematics and dynamics exercises step by step, render solution sets "
         "(Markdown, LaTeX, PDF, HTML; Spanish or English) and check students' answers.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
)


class SolveFormat(str, Enum):
    text = "text"
    json = "json"
    md = "md"
    tex = "tex"


class Form(str, Enum):
    auto = "auto"
    readable = "readable"
    cse = "cse"


@app.command()
@exit_on_error
def solve(
    file: Annotated[Path, typer.Argument(help="An exercise YAML file.", autocompletion=complete_exercise_path)],
    format: Annotated[SolveFormat, typer.Option("--format", "-f", help="text: results and steps on the terminal; json: the JSON contract; md/tex: the step-by-step solution.")] = SolveFormat.text,
    lang: Annotated[Language, typer.Option("--lang", "-l", help="Language of the prose.")] = Language.es,
    form: Annotated[Form, typer.Option("--form", help="Robots' dynamic model: readable (as a teacher writes it), cse (temporaries, then results) or auto (cse beyond 4 joints).")] = Form.auto,
    expand: Annotated[bool, typer.Option("--expand", help="JSON of the CSE form: also give tau, M, C, G as full expressions (without it they are only in results.cse: the Panda's JSON is 0.3 MB instead of 27 MB).")] = False,
    items: Annotated[bool, typer.Option("--items", help="Print the item paths a student may answer for this exercise (docs/answers.md), one per line: whole results, then their entries.")] = False,
    timeout: Timeout = DEFAULT_TIMEOUT,
    no_cache: NoCache = False,
) -> None:
    """Solve one exercise and print its results with every intermediate step."""
    from robodyn.solvers.exercise.loader import load_exercise   # sympy: not for --help
    from robodyn.solvers.solution_cache import cached_solve

    with command_time_limit(timeout):
        exercise = load_exercise(file)
        solution = cached_solve(exercise, form=form.value, cache=not no_cache)   # each names its stage
        if items:
            from robodyn.solvers.checking.keys import build_key
            from robodyn.solvers.checking.targets import answer_items
            text = "\n".join(answer_items(build_key(exercise, solution)))
        elif format is SolveFormat.json:
            from robodyn.solvers.serialize import solution_to_data
            text = json.dumps(solution_to_data(solution, expand=expand), ensure_ascii=False, indent=2, allow_nan=False)
        else:
            from robodyn.templates.rendering import render_solution
            with stage(f"rendering {format.value}"):
                text = render_solution(solution, format.value, lang.value)
    typer.echo(text)


@app.command()
def validate(
    files: Annotated[List[Path], typer.Argument(help="Exercise YAML files to check.",
                                                autocompletion=complete_exercise_path)],
) -> None:
    """Check exercise files without solving them: one located message per bad file.

    The files given together are one set: figure labels unique, {fig:label} references known."""
    failures, loaded = 0, []
    from robodyn.solvers.exercise.figure_labels import check_figure_labels
    from robodyn.solvers.exercise.loader import load_exercise   # sympy: not for --help

    for file in files:
        try:
            exercise = load_exercise(file)
        except RobodynError as error:
            failures += 1
            typer.echo(f"error: {error}", err=True)
        else:
            loaded.append(exercise)
            typer.echo(f"ok: {file} ({exercise.id}, {exercise.kind})")
    try:   # the files as one set: figure labels unique, every {fig:label} names a figure
        check_figure_labels(loaded)
    except RobodynError as error:
        failures += 1
        typer.echo(f"error: {error}", err=True)
    if failures:
        raise typer.Exit(USAGE_ERROR)


from . import check_command, export_command, render_command  # noqa: E402  (needs the app above)
from . import sheets_command  # noqa: E402

render_command.register(app)
check_command.register(app)
export_command.register(app)
sheets_command.register(app)


def _exit_on_termination(signum, frame) -> None:  # noqa: ARG001 - signal handler signature
    # SystemExit unwinds through every ``finally``: temporary files are removed on the way out
    raise SystemExit(128 + signum)


def main() -> None:  # console-script entry point
    for name in ("SIGTERM", "SIGHUP"):
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), _exit_on_termination)
    app()
