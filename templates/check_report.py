"""A check report worded for people: the JSON of ``check --format json`` (with the feedback
sentences), the terminal table and the feedback folder (one Markdown document per student).

In: a :class:`~robodyn.solvers.checking.results.CheckReport` and a language. Out:
``report_to_data`` (the check output contract, docs/answers.md), ``report_table`` (a rich
table for the terminal; student text shown as text, never markup) and ``write_feedback``
(``<student_id>.md`` per student, worded by :mod:`robodyn.templates.feedback`; the folder
is replaced as a whole).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable

from robodyn.solvers.checking.outputs import check_outputs, write_folder
from robodyn.solvers.checking.report import feedback_file_names, score_number
from robodyn.solvers.checking.results import CheckReport, ItemResult
from robodyn.templates.feedback import feedback_markdown, score_text
from robodyn.templates.feedback_text import describe_all, printable, words

__all__ = ["report_to_data", "report_table", "write_feedback"]

_VERDICT_STYLE = {"correct": "green", "partial": "yellow", "incorrect": "red", "invalid": "magenta"}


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


def report_table(report: CheckReport, lang: str = "es"):
    """The terminal table of ``robodyn check``: a row per item, a total per student."""
    from rich.markup import escape
    from rich.table import Table

    prose = words(lang)
    heading, verdicts = prose["check_table"], prose["verdicts"]
    table = Table(title=heading["title"], show_lines=False)
    for column in ("student", "exercise", "item", "verdict", "score", "feedback"):
        table.add_column(heading[column], overflow="fold", no_wrap=column in ("exercise", "item"))
    for student in report.students:
        who = f"{student.id} {student.name}".strip()
        for n, item in enumerate(student.items):
            remarks = "; ".join(filter(None, (describe_all(item.diagnoses, lang, "text", item.joints),
                                              describe_all(item.notes, lang, "text", item.joints))))
            style = _VERDICT_STYLE[item.verdict]
            table.add_row(escape(printable(who)) if n == 0 else "", escape(printable(item.exercise)),
                          escape(printable(item.item)),
                          f"[{style}]{verdicts[item.verdict]}[/{style}]",
                          f"{score_text(item.score)}/{score_text(item.max_score)}", escape(printable(remarks)))
        table.add_row("", "", f"[bold]{heading['total']}[/bold]", "",
                      f"[bold]{score_text(student.score)}/{score_text(student.max_score)}[/bold]", "",
                      end_section=True)
    return table
