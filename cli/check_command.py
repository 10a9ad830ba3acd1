"""``robodyn check``: grade students' answer files against solved exercises.

Thin: read the options, solve the keys once, run the batch, print a table (or JSON),
write the gradebook and the feedback documents. Exit 0 when every answer file was read and
every answer could be used, whatever the grades; 1 when some files, lines or answers could
not be used (each reported as ``file:line``; everything else is graded and written); 2 for
unusable arguments or keys (no answers, no key, an unreadable key file, an output that
would destroy something); 3 when ``--timeout`` runs out.
"""

from __future__ import annotations

import json
import os
import sys
from enum import Enum
from pathlib import Path
from typing import Annotated, List, Optional

import typer

from robodyn.solvers.errors import ExerciseError

from .common import DEFAULT_TIMEOUT, Language, NoCache, Timeout, exit_on_error

__all__ = ["register"]


class CheckFormat(str, Enum):
    table = "table"
    json = "json"


class GradebookFormat(str, Enum):
    csv = "csv"
    json = "json"
    moodle = "moodle"
    canvas = "canvas"




def register(app: typer.Typer) -> None:
    """Add the ``check`` command to ``app``."""

    @app.command()
    @exit_on_error
    def check(
        answers: Annotated[List[Path], typer.Argument(help="Answer files (YAML, one per student, or class CSV) or folders of them.")],
        key: Annotated[List[Path], typer.Option("--key", "-k", help="An exercise file or folder (searched recursively): the answer key, solved once. Repeat it for more: --key A --key B.")] = [],  # noqa: B006
        gradebook: Annotated[Optional[Path], typer.Option("--gradebook", help="Write the gradebook (--gradebook-format; default a CSV: student_id, student_name, exercise, item, verdict, score, max_score).")] = None,
        gradebook_format: Annotated[GradebookFormat, typer.Option("--gradebook-format", help="csv: one row per item (default); json: the same rows as objects; moodle, canvas: those platforms' grade import CSV, one row per student, one column per exercise and a total.")] = GradebookFormat.csv,
        columns: Annotated[Optional[Path], typer.Option("--columns", help="A YAML column map for class CSVs exported from an LMS quiz (one row per student, one column per question): which column is the id, the name, and which item each column holds.")] = None,
        feedback: Annotated[Optional[Path], typer.Option("--feedback", help="Folder for the feedback documents of each student (<student_id>.md, .html, .pdf), replaced as a whole.")] = None,
        feedback_format: Annotated[List[str], typer.Option("--feedback-format", help="Formats of the feedback documents: md, html, pdf (repeat the option or give a comma list; default md).")] = [],  # noqa: B006
        reveal: Annotated[bool, typer.Option("--reveal", help="Show the key's value at the step where a wrong answer departs (default: the step is named, the value is not shown).")] = False,
        class_report: Annotated[Optional[Path], typer.Option("--class-report", help="Write one HTML page with each item's verdict counts and the class's common mistakes.")] = None,
        format: Annotated[CheckFormat, typer.Option("--format", "-f", help="table: a table on the terminal; json: the JSON contract.")] = CheckFormat.table,
        jobs: Annotated[Optional[int], typer.Option("--jobs", "-j", min=1, help="Processes checking files at once (default: the number of CPUs).")] = None,
        lang: Annotated[Language, typer.Option("--lang", "-l", help="Language of the feedback.")] = Language.es,
        variants: Annotated[Optional[Path], typer.Option("--variants", help="The variants.json of robodyn sheets: each student is graded against their own numbers, and an answer that fits another student's numbers is reported (docs/variants.md).")] = None,
        timeout: Timeout = DEFAULT_TIMEOUT,
        no_cache: NoCache = False,
    ) -> None:
        """Check students' answers: a verdict per item, feedback naming the mistake, a gradebook.

        Exit code 0 when every answer could be used, 1 when some files, lines or answers
        could not (each named as file:line; the rest is graded), 2 for unusable arguments or
        keys, 3 when --timeout runs out."""
        from robodyn.solvers.checking import (
            Settings, answer_files, check_batch, check_outputs, key_files, load_keys, write_gradebook,
        )
        from robodyn.templates.check_report import report_to_data, write_feedback
        from robodyn.templates.feedback import FEEDBACK_FORMATS
        from robodyn.solvers.time_limit import command_time_limit, stage
        from robodyn.templates.feedback_text import printable

        if not key:
            raise ExerciseError(None, "no answer key: give --key with exercise files or folders",
                                hint="e.g. robodyn check answers/ --key exercises/unidad05")
        with command_time_limit(timeout):
            files = answer_files(answers)
            if not files:
                raise ExerciseError(None, "no answer files found in " + ", ".join(map(str, answers)),
                                    hint="answer files are .yaml with 'student:' or .csv")
            if gradebook is None and gradebook_format is not GradebookFormat.csv:
                raise typer.BadParameter("give --gradebook FILE to write the gradebook in",
                                         param_hint="'--gradebook-format'")
            inputs = [*files, *key_files(key), *([columns] if columns is not None else []),
                      *([variants] if variants is not None else [])]
            column_map = None
            if columns is not None:
                from robodyn.solvers.checking.column_map import read_column_map
                column_map = read_column_map(columns)
            formats = _feedback_formats(feedback_format, FEEDBACK_FORMATS)
            check_outputs(gradebook, feedback, inputs, feedback_suffixes=[f".{f}" for f in formats],
                          class_report=class_report)
            student_keys = None
            if variants is not None:
                from robodyn.solvers.checking.variant_keys import load_variant_keys
                with stage("building each student's key"):
                    loaded = load_variant_keys(key, variants, cache=not no_cache)
                keys, student_keys = loaded.keys, loaded.students
            else:
                keys = load_keys(key, cache=not no_cache)
            if not keys:
                raise ExerciseError(None, "no exercise files found in " + ", ".join(map(str, key)),
                                    hint="--key takes exercise .yaml files or folders of them")
            with _progress() as advance:
                report = check_batch(files, keys, jobs=jobs, progress=advance, columns=column_map,
                                     settings=Settings(latex_answers=feedback is not None),
                                     student_keys=student_keys)
            copies = None
            if student_keys is not None:
                from robodyn.solvers.checking.copy_detection import detect_copies
                with stage("looking for answers that fit another student's numbers"):
                    report, copies = detect_copies(report, student_keys)
            with stage("writing the outputs"):
                if gradebook is not None:
                    write_gradebook(gradebook, report, protect=inputs, format=gradebook_format.value,
                                    copies=copies)
                if feedback is not None:
                    with _progress("feedback PDF") as advance:
                        write_feedback(feedback, report, lang.value, protect=inputs, formats=formats,
                                       keys=keys, reveal=reveal, progress=advance)
                if class_report is not None:
                    from robodyn.templates.class_report import write_class_report
                    write_class_report(class_report, report, lang.value, protect=inputs)
        if format is CheckFormat.json:
            typer.echo(json.dumps(report_to_data(report, lang.value), ensure_ascii=False, indent=2))
        else:
            _print_table(report, lang.value)
            for error in report.errors:
                typer.echo(f"error: {printable(str(error))}", err=True)
        if copies is not None:
            from robodyn.templates.copy_summary import copy_summary
            typer.echo(printable(copy_summary(copies, lang.value)), err=True)
        if report.errors:   # something could not be used: said above, the rest is graded
            raise typer.Exit(1)


def _feedback_formats(values: list[str], known: tuple[str, ...]) -> list[str]:
    """``--feedback-format md,html --feedback-format pdf`` -> ``["md", "html", "pdf"]``."""
    chosen = [part.strip().lower() for value in values for part in value.split(",") if part.strip()]
    for fmt in chosen:
        if fmt not in known:
            raise typer.BadParameter(f"{fmt!r} is not one of {', '.join(map(repr, known))}",
                                     param_hint="'--feedback-format'")
    return [fmt for fmt in known if fmt in chosen] or ["md"]


class _progress:
    """A rich progress bar on stderr when it is a terminal; otherwise nothing."""

    def __init__(self, description: str = "check"):
        self._description = description

    def __enter__(self):
        self._bar = None
        if not sys.stderr.isatty() or os.environ.get("TERM") == "dumb":
            return None
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn
        self._bar = Progress("[progress.description]{task.description}", BarColumn(), MofNCompleteColumn(),
                             TimeRemainingColumn(), console=Console(stderr=True), transient=True)
        self._task = None

        def advance(done: int, total: int) -> None:
            if self._task is None:
                self._bar.start()
                self._task = self._bar.add_task(self._description, total=total)
            self._bar.update(self._task, completed=done)

        return advance

    def __exit__(self, *exc):
        if self._bar is not None:
            self._bar.stop()
        return False


def _print_table(report, lang: str) -> None:
    from rich.console import Console

    from robodyn.templates.check_report import report_table
    Console(soft_wrap=False, width=None if sys.stdout.isatty() else 160).print(report_table(report, lang))
