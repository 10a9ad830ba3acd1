"""The class report of ``check --class-report FILE.html``: one self-contained HTML page.

In: a :class:`~robodyn.solvers.checking.class_summary.ClassSummary` (counted by
:mod:`robodyn.solvers.checking.class_summary`; nothing is counted here) and a language.
Out: per item a bar chart of the verdict counts (matplotlib, Agg backend, imported only
when a report is made, embedded as a base64 PNG) and the shared mistakes, worded like
"12 of 30 dropped m₁ in τ₁" (``class_report`` of ``templates/i18n/<lang>/checking.yaml``).
Student text (exercise and item names, what a sentence quotes) is escaped.
"""

from __future__ import annotations

import io
from dataclasses import replace
from pathlib import Path
from typing import Iterable

from markupsafe import Markup

from robodyn.solvers.output_files import write_atomic
from robodyn.templates.feedback import _html, _protect, _template
from robodyn.templates.feedback_text import _format, describe, entry_name, result_name, words
from robodyn.templates.notation import joint_indices
from robodyn.templates.messages import fill

__all__ = ["class_report_html", "write_class_report"]

_COLOURS = {"correct": "#27ae60", "follow_through": "#2c6fbb", "partial": "#d4a017",
            "incorrect": "#c0392b", "invalid": "#8e44ad"}


def _chart(verdicts: dict[str, int], labels: dict[str, str], axis: str) -> str:
    """A horizontal bar chart of the verdict counts as a ``data:image/png`` URI."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    from robodyn.templates.figures import data_uri

    names = list(verdicts)
    figure = Figure(figsize=(5.2, 1.9), dpi=100)
    ax = figure.add_subplot()
    ax.barh(range(len(names)), [verdicts[n] for n in names], color=[_COLOURS.get(n, "#777") for n in names])
    ax.set_yticks(range(len(names)), [labels.get(n, n) for n in names])
    ax.invert_yaxis()
    ax.set_xlabel(axis)
    top = max(verdicts.values(), default=0)
    ax.set_xlim(0, max(top, 1) * 1.12)
    ax.xaxis.get_major_locator().set_params(integer=True)
    for n, name in enumerate(names):
        ax.text(verdicts[name] + max(top, 1) * 0.01, n, str(verdicts[name]), va="center", fontsize=9)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", metadata={"Software": None})
    return data_uri(buffer.getvalue(), "image/png")


def _where(mistake, item: str) -> str:
    """Where a mistake is: the entry it names (``M₁,₁``), else the item (``τ₁``), as math."""
    diagnosis = mistake.diagnosis
    if diagnosis.entry:
        return f"${entry_name(diagnosis.data.get('result', ''), diagnosis.entry, 'latex')}$"
    name = result_name(item, "latex")
    return f"${name}$" if name else _protect(item)


def _mistake(mistake, total: int, item: str, lang: str) -> Markup:
    sentences = words(lang)["class_report"]["mistake"]
    diagnosis = mistake.diagnosis
    values = {"count": mistake.count, "total": total, "where": _where(mistake, item)}
    template = sentences.get(diagnosis.kind)
    if template is not None:
        indices = joint_indices(mistake.joints)
        values.update({name: _format(value, "latex", indices, _protect) for name, value in diagnosis.data.items()})
        if diagnosis.terms:
            values["term"] = _format(diagnosis.terms[0], "latex", indices, _protect)
        try:
            return _html(fill(template, values))
        except Exception:  # noqa: BLE001 - a sentence quoting data this diagnosis has not: the general one
            pass
    try:   # the diagnosis's own sentence, without the entry (already in "where")
        text = describe(replace(diagnosis, entry=None), lang, "latex", mistake.joints, _protect)
    except Exception:  # noqa: BLE001 - it quotes what one student wrote, left out of the count
        return _html(fill(sentences["another"], values))
    return _html(fill(sentences["other"], {**values, "text": text}))


def class_report_html(summary, lang: str = "es") -> str:
    """The class report page (self-contained: inline style, embedded PNG charts, MathML)."""
    prose = words(lang)
    words_ = prose["class_report"]
    verdicts = prose["verdicts"]
    items = []
    for item in summary.items:
        name = result_name(item.item, "latex")
        items.append({
            "heading": _html(fill(words_["item"], {"exercise": _protect(item.exercise),
                                                   "item": f"${name}$" if name else _protect(item.item)})),
            "path": item.item, "exercise": item.exercise,
            "answered": fill(words_["answered"], {"total": item.total}),
            "chart": _chart(item.verdicts, verdicts, words_["count_axis"]),
            "alt": ", ".join(f"{verdicts.get(k, k)}: {v}" for k, v in item.verdicts.items()),
            "mistakes": [_mistake(m, item.total, item.item, lang) for m in item.mistakes]})
    return _template("class.html").render(
        lang=lang, title=words_["title"], words=words_, items=items,
        summary=fill(words_["summary"], {"students": summary.students, "items": len(summary.items)}))


def write_class_report(path: str | Path, report, lang: str = "es", *, protect: Iterable[Path] = ()) -> Path:
    """Count the class's verdicts and mistakes and write the page atomically (never over one
    of ``protect``, the inputs)."""
    from robodyn.solvers.checking.class_summary import summarise
    return write_atomic(Path(path), class_report_html(summarise(report), lang), protect=protect)

