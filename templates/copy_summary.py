"""The summary line of ``check --variants``: how many answers fit another student's numbers.

In: the :class:`~robodyn.solvers.checking.copy_detection.CopyFinding` list and a language.
Out: one line (and one line per pair of students), worded by ``templates/i18n/<lang>/checking.yaml``
(``copy_summary``).
"""

from __future__ import annotations

from robodyn.templates.messages import catalog, fill

__all__ = ["copy_summary"]


def copy_summary(copies, lang: str) -> str:
    words = catalog(lang)["copy_summary"]
    if not copies:
        return words["none"]
    pairs: dict[tuple[str, str], list[str]] = {}
    for found in copies:
        pairs.setdefault((found.student, found.other), []).append(f"{found.exercise} {found.item}")
    answers = {(c.student, c.exercise, c.item) for c in copies}
    lines = [fill(words["some"], {"answers": len(answers), "students": len({c.student for c in copies})})]
    lines += [fill(words["pair"], {"student": student, "other": other, "items": ", ".join(items)})
              for (student, other), items in pairs.items()]
    return "\n".join(lines)
