"""A student's checked answers -> their feedback document (Markdown with LaTeX math).

In: a :class:`~robodyn.solvers.checking.results.StudentResult` and a language. Out: the
text of ``templates/feedback/student.md``: the student, the score, then per exercise each
item with its verdict, the answer (in textbook LaTeX when it was parsed, else as written in
a code span) and the sentences of what is wrong. Everything the student wrote (name, id,
file name, exercise and item names) is escaped, so it cannot become a heading, HTML, a
link or TeX.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

import jinja2

from robodyn.solvers.checking.report import score_number
from robodyn.templates.feedback_text import describe, describe_all, escape_markdown, words
from robodyn.templates.messages import TEMPLATES, fill
from robodyn.templates.notation import joint_indices, latex

if TYPE_CHECKING:  # the results are only read here (and the checking package imports this one)
    from robodyn.solvers.checking.results import ItemResult, StudentResult

__all__ = ["feedback_markdown", "score_text"]


def score_text(value: float) -> str:
    """9.0 -> ``9``, 0.6666666 -> ``0.6667``: the gradebook's number (one rounding rule)."""
    return str(score_number(value))


@functools.lru_cache(maxsize=1)
def _template() -> jinja2.Template:
    environment = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES / "feedback"),
                                     trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
                                     undefined=jinja2.StrictUndefined, autoescape=False)
    return environment.get_template("student.md")


def _code(text: str) -> str:
    """Text for a code span: no backtick or line break can close it."""
    return " ".join(text.replace("`", "'").splitlines())


def _latex(item: ItemResult) -> str | None:
    """The parsed answer in textbook LaTeX; None (shown as written) if it cannot be printed."""
    if item.parsed is None:
        return None
    try:
        return latex(item.parsed, joints=joint_indices(item.joints))
    except Exception:  # noqa: BLE001 - one answer that cannot be printed never loses the documents
        return None


def _item(item: ItemResult, lang: str, verdicts) -> dict:
    return {"path": _code(item.item), "verdict": verdicts[item.verdict],
            "score": score_text(item.score), "max_score": score_text(item.max_score),
            "latex": _latex(item),
            "code": _code(item.answer),
            "diagnoses": [describe(d, lang, "latex", item.joints) for d in item.diagnoses],
            "note": describe_all(item.notes, lang, "latex", item.joints) if item.notes else ""}


def feedback_markdown(student: StudentResult, lang: str = "es") -> str:
    """The feedback document of one student (Markdown with LaTeX math)."""
    prose = words(lang)
    doc, verdicts = prose["feedback_document"], prose["verdicts"]
    exercises: list[dict] = []
    for item in student.items:
        if not exercises or exercises[-1]["id"] != item.exercise:
            exercises.append({"id": item.exercise, "answers": [],
                              "heading": fill(doc["exercise"], {"exercise": escape_markdown(item.exercise)})})
        exercises[-1]["answers"].append(_item(item, lang, verdicts))
    return _template().render(
        title=fill(doc["title"], {"name": escape_markdown(student.name or student.id),
                                  "id": escape_markdown(student.id)}),
        source=fill(doc["source"], {"source": escape_markdown(student.source)}),
        score=fill(doc["score"], {"score": score_text(student.score), "max_score": score_text(student.max_score)}),
        exercises=exercises, answer_word=doc["answer"], note_word=doc["note"])
