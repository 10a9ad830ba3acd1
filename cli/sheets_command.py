"""``robodyn sheets``: one problem sheet per student with their own numbers, the teacher's key
and ``variants.json`` (docs/variants.md).

Thin: read the roster, draw and solve (each exercise solved once), write the folder. Exit 0
when everything is written; 2 for a bad exercise file, roster or output folder.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated, List

import typer

from .common import DEFAULT_TIMEOUT, Language, NoCache, Timeout, exit_on_error

__all__ = ["register"]


class SheetFormat(str, Enum):
    pdf = "pdf"
    html = "html"


class KeyFormat(str, Enum):
    solutions = "solutions"
    table = "table"


def register(app: typer.Typer) -> None:
    """Add the ``sheets`` command to ``app``."""

    @app.command()
    @exit_on_error
    def sheets(
        paths: Annotated[List[Path], typer.Argument(help="Exercise files or folders; those with variants: get each student's numbers.")],
        roster: Annotated[Path, typer.Option("--roster", help="The class: a CSV with the columns student_id,name[,email] (UTF-8, a header row).")],
        seed: Annotated[str, typer.Option("--seed", help="Any text; the same seed and student id always give the same numbers.")],
        out: Annotated[Path, typer.Option("--output", "-o", help="The folder to write: <student_id>.pdf (or .html), key.pdf, variants.json.")],
        format: Annotated[SheetFormat, typer.Option("--format", "-f", help="pdf (one TeX run for the class) or html.")] = SheetFormat.pdf,
        lang: Annotated[Language, typer.Option("--lang", "-l", help="Language of the prose.")] = Language.es,
        key_format: Annotated[KeyFormat, typer.Option("--key-format", help="solutions: one section per student with the worked solution at their numbers; table: one table of every student's numeric answers.")] = KeyFormat.solutions,
        timeout: Timeout = DEFAULT_TIMEOUT,
        no_cache: NoCache = False,
    ) -> None:
        """Write each student's problem sheet with their own numbers, the key and variants.json."""
        from robodyn.solvers.exercise.loader import exercise_files
        from robodyn.solvers.time_limit import command_time_limit
        from robodyn.solvers.variants.class_sheets import class_variants
        from robodyn.solvers.variants.roster import read_roster
        from robodyn.templates.class_sheets import write_sheets

        from .check_command import _progress

        with command_time_limit(timeout):
            students = read_roster(roster)
            inputs = [roster, *exercise_files(paths)]
            if out.exists() and not out.is_dir():
                from robodyn.solvers.errors import OutputError
                raise OutputError(f"{out} exists and is not a folder")
            with _progress("solving") as advance:
                variants = class_variants(paths, students, seed, cache=not no_cache, progress=advance)
            with _progress("sheets") as advance:
                written = write_sheets(out, variants, format.value, lang.value,
                                       key_format=key_format.value, protect=inputs, progress=advance)
        typer.echo(f"wrote {len(written)} files in {out}: {len(students)} sheets, key.{format.value}, variants.json")
