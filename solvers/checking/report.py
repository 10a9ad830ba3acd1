"""A check report -> its outputs: JSON data, the gradebook CSV, feedback documents.

In: a :class:`~robodyn.solvers.checking.check.CheckReport` and a language. Out:
``report_to_data`` (the check output JSON contract, docs/answers.md), ``write_gradebook``
(CSV ``student_id, student_name, exercise, item, verdict, score, max_score``) and
``write_feedback`` (one Markdown document per student, ``<student_id>.md``: each item, the
answer in textbook notation, the verdict and what is wrong).
"""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path
from typing import Any, Iterable

from robodyn.solvers.checking.check import CheckReport, ItemResult, StudentResult
from robodyn.solvers.errors import OutputError
from robodyn.solvers.output_files import write_atomic
from robodyn.solvers.checking.diagnosis import describe, describe_all, prose

__all__ = ["report_to_data", "write_gradebook", "write_feedback", "feedback_markdown",
           "score_text", "GRADEBOOK_COLUMNS"]

GRADEBOOK_COLUMNS = ("student_id", "student_name", "exercise", "item", "verdict", "score", "max_score")


def _number(value: float) -> int | float:
    """9.0 -> 9, 0.6666666 -> 0.6667: scores read like a teacher writes them."""
    value = round(float(value), 4)
    return int(value) if value.is_integer() else value


def score_text(value: float) -> str:
    return str(_number(value))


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
    one of ``protect``, the input files)."""
    buffer = io.StringIO(newline="")
    writer = csv.writer(buffer)
    writer.writerow(GRADEBOOK_COLUMNS)
    for student in report.students:
        for item in student.items:
            writer.writerow([student.id, student.name, item.exercise, item.item, item.verdict,
                             _number(item.score), _number(item.max_score)])
    write_atomic(path, buffer.getvalue(), protect=protect)


def _fill(sentence: str, **values: Any) -> str:
    return re.sub(r"<<(\w+)>>", lambda m: str(values[m.group(1)]), sentence)


def _answer_markdown(item: ItemResult) -> str:
    if item.answer_latex is None:
        text = item.answer.replace("`", "'")
        return f"`{text}`" if text else "—"
    return f"$${item.answer_latex}$$"


def feedback_markdown(student: StudentResult, lang: str = "es") -> str:
    """The feedback document of one student (Markdown with LaTeX math)."""
    words = prose(lang)
    doc, verdicts = words["document"], words["verdicts"]
    lines = [f"# {_fill(doc['title'], name=student.name or student.id, id=student.id)}", "",
             _fill(doc["source"], source=student.source), "",
             f"**{_fill(doc['score'], score=score_text(student.score), max_score=score_text(student.max_score))}**"]
    exercise = None
    for item in student.items:
        if item.exercise != exercise:
            exercise = item.exercise
            lines += ["", f"## {_fill(doc['exercise'], exercise=exercise)}"]
        lines += ["", f"### `{item.item}` — {verdicts[item.verdict]} "
                      f"({score_text(item.score)} / {score_text(item.max_score)})", "",
                  f"{doc['answer']}:", "", _answer_markdown(item)]
        if item.diagnoses:
            lines.append("")
        lines += [f"- {describe(d, lang, 'latex', item.joints)}" for d in item.diagnoses]
        if item.notes:
            lines += ["", f"*{doc['note']}: {describe_all(item.notes, lang, 'latex', item.joints)}*"]
    return "\n".join(lines) + "\n"


def _file_name(student_id: str) -> str:
    """A student id as a safe file name (no folders, no hidden files)."""
    name = re.sub(r"[^\w.-]", "_", student_id).lstrip(".")
    return name or "student"


def write_feedback(folder: str | Path, report: CheckReport, lang: str = "es", *,
                   protect: Iterable[Path] = ()) -> list[Path]:
    """Write ``<student_id>.md`` for every student; returns the paths written."""
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise OutputError(f"{folder}: cannot create the feedback folder ({error.strerror})") from None
    written: list[Path] = []
    used: set[str] = set()
    for student in report.students:
        stem = _file_name(student.id)
        candidate, n = stem, 1
        while candidate in used:  # the same id in two files: keep both documents
            n += 1
            candidate = f"{stem}-{n}"
        used.add(candidate)
        path = folder / f"{candidate}.md"
        written.append(write_atomic(path, feedback_markdown(student, lang), protect=protect))
    return written
