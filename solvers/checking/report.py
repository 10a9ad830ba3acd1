"""A check report -> its data outputs: the gradebook CSV and the feedback files' names.

In: a :class:`~robodyn.solvers.checking.results.CheckReport`. Out: ``write_gradebook``
(CSV ``student_id, student_name, exercise, item, verdict, score, max_score``: verdicts and
numbers, no sentences) and ``feedback_file_names`` (one bounded, safe name per student).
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
from pathlib import Path
from typing import Any, Iterable

from robodyn.solvers.checking.outputs import check_outputs, file_stem
from robodyn.solvers.checking.results import CheckReport
from robodyn.solvers.output_files import write_atomic

__all__ = ["write_gradebook", "feedback_file_names", "neutralised", "score_number",
           "GRADEBOOK_COLUMNS"]

GRADEBOOK_COLUMNS = ("student_id", "student_name", "exercise", "item", "verdict", "score", "max_score")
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


def write_gradebook(path: str | Path, report: CheckReport, *, protect: Iterable[Path] = (),
                    copies: Iterable | None = None) -> None:
    """One row per graded item, UTF-8 CSV with a header, written atomically (never over
    one of ``protect``, the input files, nor over a device, FIFO or folder). A student
    none of whose answers could be used still has a row (no exercise, no item, ``invalid``,
    0 of 0): the gradebook lists everyone with a readable id. ``copies`` (``check
    --variants``, :mod:`.copy_detection`) adds the column ``fits_variant_of``: the students
    whose numbers a wrong answer fits."""
    check_outputs(Path(path), None, protect)
    buffer = io.StringIO(newline="")
    writer = csv.writer(buffer)
    fits: dict | None = None
    if copies is not None:
        fits = {}
        for found in copies:
            fits.setdefault((found.student, found.exercise, found.item), []).append(found.other)
    writer.writerow(GRADEBOOK_COLUMNS + (("fits_variant_of",) if fits is not None else ()))
    for student in report.students:
        rows = [(item.exercise, item.item, item.verdict, score_number(item.score),
                 score_number(item.max_score))
                + ((" ".join(fits.get((student.id, item.exercise, item.item), ())),) if fits is not None else ())
                for item in student.items] or [("", "", "invalid", 0, 0) + (("",) if fits is not None else ())]
        for row in rows:
            writer.writerow([neutralised(cell) for cell in (student.id, student.name, *row)])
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
