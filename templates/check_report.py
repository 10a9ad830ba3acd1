"""A check report worded for people: the JSON of ``check --format json`` (with the feedback
sentences) and the feedback folder (one Markdown document per student).

In: a :class:`~robodyn.solvers.checking.results.CheckReport` and a language. Out:
``report_to_data`` (the check output contract, docs/answers.md) and ``write_feedback``
(``<student_id>.md`` per student, worded by :mod:`robodyn.templates.feedback`; the folder
is replaced as a whole).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable

from robodyn.solvers.checking.outputs import check_outputs, write_folder
from robodyn.solvers.checking.report import feedback_file_names, score_number
from robodyn.solvers.checking.results import CheckReport, ItemResult
from robodyn.templates.feedback import feedback_markdown
from robodyn.templates.feedback_text import describe_all

__all__ = ["report_to_data", "write_feedback"]


def _item_data(item: ItemResult, lang: str) -> dict[str, Any]:
    return {"exercise": item.exercise, "item": item.item, "answer": item.answer,
            "verdict": item.verdict, "score": score_number(item.score), "max_score": score_number(item.max_score),
            "feedback": describe_all(item.diagnoses, lang, "text", item.joints),
            "note": describe_all(item.notes, lang, "text", item.joints)}


def report_to_data(report: CheckReport, lang: str = "es") -> dict[str, Any]:
    """The JSON object of ``robodyn check --format json``."""
    return {
        "students": [{"id": s.id, "name": s.name, "source": s.source, "score": score_number(s.score),
                      "max_score": score_number(s.max_score),
                      "items": [_item_data(item, lang) for item in s.items]}
                     for s in report.students],
        "errors": [{"file": e.file, "line": e.line, "message": e.message} for e in report.errors],
    }


def write_feedback(folder: str | Path, report: CheckReport, lang: str = "es", *,
                   protect: Iterable[Path] = ()) -> list[Path]:
    """Replace ``folder`` with one feedback document per student; returns the paths written.
    Refused (OutputError) when the folder holds or is inside one of ``protect`` (the inputs)."""
    check_outputs(None, Path(folder), protect)
    documents = {name: feedback_markdown(student, lang)
                 for name, student in zip(feedback_file_names(report), report.students)}
    return write_folder(folder, documents)
