"""A check report -> its data outputs: the gradebook and the feedback files' names.

In: a :class:`~robodyn.solvers.checking.results.CheckReport`. Out: ``write_gradebook``
(``csv``, the default: ``student_id, student_name, exercise, item, verdict, score,
max_score``, verdicts and numbers, no sentences; ``json``: the same rows as a list of
objects; ``moodle`` and ``canvas``: those platforms' grade import CSVs, one row per student,
:mod:`.gradebook_lms`) and ``feedback_file_names`` (one bounded, safe name per student).
What is worded for people — the JSON's feedback sentences and the feedback documents —
is :mod:`robodyn.templates.check_report`'s.

Gradebook cells a spreadsheet would run as a formula (starting with ``=``, ``+``, ``-``,
``@``, a tab or a carriage return) get a leading ``'`` unless they are numbers (OWASP):

>>> [neutralised(cell) for cell in ("=HYPERLINK(1)", "-0.5", "+1", "@x", "Ana", 3)]
["'=HYPERLINK(1)", '-0.5', '+1', "'@x", 'Ana', 3]
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any, Iterable

from robodyn.solvers.checking.outputs import check_outputs, file_stem
from robodyn.solvers.checking.results import CheckReport
from robodyn.solvers.output_files import write_atomic

__all__ = ["write_gradebook", "gradebook_rows", "feedback_file_names", "neutralised", "score_number",
           "GRADEBOOK_COLUMNS", "GRADEBOOK_FORMATS"]

GRADEBOOK_COLUMNS = ("student_id", "student_name", "exercise", "item", "verdict", "score", "max_score")
GRADEBOOK_FORMATS = ("csv", "json", "moodle", "canvas")
_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def score_number(value: float) -> int | float:
    """9.0 -> 9, 0.6666666 -> 0.6667: scores read like a teacher writes them."""
    value = round(float(value), 4)
    return int(value) if value.is_integer() else value


def neutralised(cell: Any) -> Any:
    """A text cell that a spreadsheet would read as a formula, made inert with ``'``."""
    if not isinstance(cell, str) or not cell.startswith(_FORMULA_START):
        return cell
    try:
        float(cell)
    except ValueError:
        return "'" + cell
    return cell


def gradebook_rows(report: CheckReport, copies: Iterable | None = None) -> list[list[Any]]:
    """The item gradebook's rows, without the header: one per graded item. A student none
    of whose answers could be used still has a row (no exercise, no item, ``invalid``, 0 of
    0): the gradebook lists everyone with a readable id. ``copies`` (``check --variants``,
    :mod:`.copy_detection`) adds a last cell, ``fits_variant_of``: the students whose
    numbers a wrong answer fits."""
    fits: dict[tuple, list[str]] | None = None
    if copies is not None:
        fits = {}
        for found in copies:
            fits.setdefault((found.student, found.exercise, found.item), []).append(found.other)
    rows = []
    for student in report.students:
        items = [[item.exercise, item.item, item.verdict, score_number(item.score),
                  score_number(item.max_score)]
                 + ([" ".join(fits.get((student.id, item.exercise, item.item), ()))] if fits is not None else [])
                 for item in student.items] \
            or [["", "", "invalid", 0, 0] + ([""] if fits is not None else [])]
        rows += [[student.id, student.name, *item] for item in items]
    return rows


def write_gradebook(path: str | Path, report: CheckReport, *, protect: Iterable[Path] = (),
                    format: str = "csv", copies: Iterable | None = None) -> None:
    """The gradebook in ``format`` (one of :data:`GRADEBOOK_FORMATS`), UTF-8, written
    atomically (never over one of ``protect``, the input files, nor over a device, FIFO or
    folder). ``csv``: one row per graded item with a header; ``json``: those rows as
    objects keyed by :data:`GRADEBOOK_COLUMNS`; ``moodle``, ``canvas``: one row per student
    (:func:`~robodyn.solvers.checking.gradebook_lms.lms_rows`). ``copies`` (``check
    --variants``) adds the column ``fits_variant_of`` to ``csv`` and ``json``."""
    check_outputs(Path(path), None, protect)
    columns = GRADEBOOK_COLUMNS + (("fits_variant_of",) if copies is not None else ())
    if format == "json":
        data = [dict(zip(columns, row)) for row in gradebook_rows(report, copies)]
        write_atomic(path, json.dumps(data, ensure_ascii=False, indent=2) + "\n", protect=protect)
        return
    if format == "csv":
        rows = [list(columns)] + [[neutralised(cell) for cell in row] for row in gradebook_rows(report, copies)]
    elif format in ("moodle", "canvas"):
        from robodyn.solvers.checking.gradebook_lms import lms_rows
        rows = lms_rows(report, format)
    else:
        raise ValueError(f"unknown gradebook format {format!r}")
    buffer = io.StringIO(newline="")
    csv.writer(buffer).writerows(rows)
    write_atomic(path, buffer.getvalue(), protect=protect)


def feedback_file_names(report: CheckReport, suffix: str = ".md") -> list[str]:
    """``<stem><suffix>`` (``.md``, ``.html``, ``.pdf``) per student, in order: bounded safe
    stems, ``-2``, ``-3``... when two ids give the same stem (the same stem in every format)."""
    names: list[str] = []
    used: set[str] = set()
    for student in report.students:
        stem = file_stem(student.id)
        candidate, n = stem, 1
        while candidate in used:  # two ids with one stem: keep both documents
            n += 1
            candidate = f"{stem}-{n}"
        used.add(candidate)
        names.append(f"{candidate}{suffix}")
    return names
