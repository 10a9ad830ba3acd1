"""A check report -> its outputs: JSON data, the gradebook CSV, the feedback folder.

In: a :class:`~robodyn.solvers.checking.results.CheckReport` and a language. Out:
``report_to_data`` (the check output JSON contract, docs/answers.md), ``write_gradebook``
(CSV ``student_id, student_name, exercise, item, verdict, score, max_score``) and
``write_feedback`` (one Markdown document per student, ``<student_id>.md``, worded by
:mod:`robodyn.templates.feedback`; the folder is replaced as a whole).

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

from robodyn.solvers.checking.outputs import check_outputs, file_stem, write_folder
from robodyn.solvers.checking.results import CheckReport, ItemResult
from robodyn.solvers.output_files import write_atomic
from robodyn.templates.feedback import feedback_markdown
from robodyn.templates.feedback_text import describe_all

__all__ = ["report_to_data", "write_gradebook", "write_feedback", "feedback_file_names",
           "neutralised", "GRADEBOOK_COLUMNS"]

GRADEBOOK_COLUMNS = ("student_id", "student_name", "exercise", "item", "verdict", "score", "max_score")
_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def _number(value: float) -> int | float:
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


def _item_data(item: ItemResult, lang: str) -> dict[str, Any]:
    return {"exercise": item.exercise, "item": item.item, "answer": item.answer,
            "verdict": item.verdict, "score": _number(item.score), "max_score": _number(item.max_score),
            "feedback": describe_all(item.diagnoses, lang, "text", item.joints),
            "note": describe_all(item.notes, lang, "text", item.joints)}


def report_to_data(report: CheckReport, lang: str = "es") -> dict[str, Any]:
    """The JSON object of ``robodyn check --format json``."""
    return {
        "students": [{"id": s.id, "name": s.name, "source": s.source, "score": _number(s.score),
                      "max_score": _number(s.max_score),
                      "items": [_item_data(item, lang) for item in s.items]}
                     for s in report.students],
        "errors": [{"file": e.file, "line": e.line, "message": e.message} for e in report.errors],
    }


def write_gradebook(path: str | Path, report: CheckReport, *, protect: Iterable[Path] = ()) -> None:
    """One row per graded item, UTF-8 CSV with a header, written atomically (never over
    one of ``protect``, the input files, nor over a device, FIFO or folder)."""
    check_outputs(Path(path), None, protect)
    buffer = io.StringIO(newline="")
    writer = csv.writer(buffer)
    writer.writerow(GRADEBOOK_COLUMNS)
    for student in report.students:
        for item in student.items:
            writer.writerow([neutralised(cell) for cell in (
                student.id, student.name, item.exercise, item.item, item.verdict,
                _number(item.score), _number(item.max_score))])
    write_atomic(path, buffer.getvalue(), protect=protect)


def feedback_file_names(report: CheckReport) -> list[str]:
    """``<stem>.md`` per student, in order: bounded safe stems, ``-2``, ``-3``... when two
    ids give the same stem."""
    names: list[str] = []
    used: set[str] = set()
    for student in report.students:
        stem = file_stem(student.id)
        candidate, n = stem, 1
        while candidate in used:  # two ids with one stem: keep both documents
            n += 1
            candidate = f"{stem}-{n}"
        used.add(candidate)
        names.append(f"{candidate}.md")
    return names


def write_feedback(folder: str | Path, report: CheckReport, lang: str = "es", *,
                   protect: Iterable[Path] = ()) -> list[Path]:
    """Replace ``folder`` with one feedback document per student; returns the paths written.
    Refused (OutputError) when the folder holds or is inside one of ``protect`` (the inputs)."""
    check_outputs(None, Path(folder), protect)
    documents = {name: feedback_markdown(student, lang)
                 for name, student in zip(feedback_file_names(report), report.students)}
    return write_folder(folder, documents)
