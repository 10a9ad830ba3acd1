"""A check report worded for people: the JSON of ``check --format json`` (with the feedback
sentences), the terminal table and the feedback folder (documents per student).

In: a :class:`~robodyn.solvers.checking.results.CheckReport` and a language. Out:
``report_to_data`` (the check output contract, docs/answers.md), ``report_table`` (a rich
table for the terminal; student text shown as text, never markup; entries named ``M₁,₁``)
and ``write_feedback`` (``<student_id>.md``, ``.html`` and/or ``.pdf`` per student, worded
by :mod:`robodyn.templates.feedback`; the folder is replaced as a whole).
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

from robodyn.solvers.checking.outputs import check_outputs, write_folder
from robodyn.solvers.checking.report import feedback_file_names, score_number
from robodyn.solvers.checking.results import CheckReport, ItemResult
from robodyn.templates.feedback import FEEDBACK_FORMATS, feedback_document, score_text
from robodyn.templates.feedback_text import consistent_sentence, describe_all, printable, words

__all__ = ["report_to_data", "report_table", "write_feedback"]

_VERDICT_STYLE = {"correct": "green", "follow_through": "cyan", "partial": "yellow", "incorrect": "red",
                  "invalid": "magenta"}


def _remarks(item: ItemResult, lang: str, style: str) -> str:
    """What is wrong, one line: a follow-through answer's earlier answers first."""
    parts = [consistent_sentence(item.consistent_with, lang, style, joints=item.joints)] \
        if item.consistent_with else []
    parts.append(describe_all(item.diagnoses, lang, style, item.joints))
    return "; ".join(filter(None, parts))


def _item_data(item: ItemResult, lang: str) -> dict[str, Any]:
    return {"exercise": item.exercise, "item": item.item, "answer": item.answer,
            "verdict": item.verdict, "score": score_number(item.score), "max_score": score_number(item.max_score),
            "feedback": _remarks(item, lang, "text"),
            "note": describe_all(item.notes, lang, "text", item.joints),
            "consistent_with": [{"item": path, "answer": answer} for path, answer in item.consistent_with],
            "departs": item.departs}


def report_to_data(report: CheckReport, lang: str = "es") -> dict[str, Any]:
    """The JSON object of ``robodyn check --format json``."""
    return {
        "students": [{"id": s.id, "name": s.name, "source": s.source, "score": score_number(s.score),
                      "max_score": score_number(s.max_score),
                      "items": [_item_data(item, lang) for item in s.items]}
                     for s in report.students],
        "errors": [{"file": e.file, "line": e.line, "message": e.message} for e in report.errors],
    }


def _pdf(student, lang: str, keys, reveal: bool) -> bytes:
    """One student's PDF: the LaTeX source compiled in a private temporary folder."""
    from robodyn.templates.pdf import compile_pdf
    with tempfile.TemporaryDirectory(prefix="robodyn-feedback-") as work:
        source = Path(work) / "feedback.tex"
        source.write_text(feedback_document(student, "tex", lang, keys=keys, reveal=reveal), encoding="utf-8")
        return compile_pdf(source).read_bytes()


def write_feedback(folder: str | Path, report: CheckReport, lang: str = "es", *,
                   protect: Iterable[Path] = (), formats: Iterable[str] = ("md",),
                   keys: Mapping | None = None, reveal: bool = False,
                   progress: Callable[[int, int], None] | None = None) -> list[Path]:
    """Replace ``folder`` with the feedback documents of every student, one per format
    (``md``, ``html``, ``pdf``); returns the paths written. ``keys`` name the step where a
    wrong answer departs from the key, ``reveal`` shows the key's value there; ``progress``
    is called with (done, total) as PDFs are compiled. Refused (OutputError) when the folder
    holds or is inside one of ``protect`` (the inputs)."""
    formats = [fmt for fmt in FEEDBACK_FORMATS if fmt in set(formats)]
    check_outputs(None, Path(folder), protect, feedback_suffixes=[f".{fmt}" for fmt in formats])
    documents: dict[str, str | bytes] = {}
    for fmt in formats:
        names = feedback_file_names(report, f".{fmt}")
        if fmt != "pdf":
            documents.update({name: feedback_document(student, fmt, lang, keys=keys, reveal=reveal)
                              for name, student in zip(names, report.students)})
            continue
        from robodyn.solvers.time_limit import stage
        with stage("compiling the feedback PDFs"):
            for done, (name, student) in enumerate(zip(names, report.students), 1):
                documents[name] = _pdf(student, lang, keys, reveal)
                if progress is not None:
                    progress(done, len(names))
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
            remarks = "; ".join(filter(None, (_remarks(item, lang, "unicode"),
                                              describe_all(item.notes, lang, "unicode", item.joints))))
            style = _VERDICT_STYLE[item.verdict]
            table.add_row(escape(printable(who)) if n == 0 else "", escape(printable(item.exercise)),
                          escape(printable(item.item)),
                          f"[{style}]{verdicts[item.verdict]}[/{style}]",
                          f"{score_text(item.score)}/{score_text(item.max_score)}", escape(printable(remarks)))
        table.add_row("", "", f"[bold]{heading['total']}[/bold]", "",
                      f"[bold]{score_text(student.score)}/{score_text(student.max_score)}[/bold]", "",
                      end_section=True)
    return table
