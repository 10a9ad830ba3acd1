"""A check report -> what the class did per item, as data: verdict counts and the mistakes
several students made (the class report of ``check --class-report``, worded by
:mod:`robodyn.templates.class_report`).

In: a :class:`~robodyn.solvers.checking.results.CheckReport`. Out: a :class:`ClassSummary`,
one :class:`ItemSummary` per (exercise, item) in the order they first appear: how many
students answered it, how many got each verdict, and each named mistake (a
:class:`~robodyn.solvers.checking.diagnosis.Diagnosis` with what the students wrote left
out: a parse error's message, the value written) with the number of students who made it,
most frequent first.

>>> import sympy as sp
>>> from robodyn.solvers.checking.diagnosis import Diagnosis
>>> from robodyn.solvers.checking.results import CheckReport, ItemResult, StudentResult
>>> m1 = sp.Symbol("m1")
>>> dropped = ItemResult("e1", "tau.1", "m2", "incorrect", 0, 1, (Diagnosis("missing_term", terms=(m1,)),))
>>> right = ItemResult("e1", "tau.1", "m1 + m2", "correct", 1, 1)
>>> report = CheckReport(tuple(StudentResult(n, "", "", (item,)) for n, item in
...                            (("A", dropped), ("B", dropped), ("C", right))), ())
>>> item = summarise(report).items[0]
>>> item.total, item.verdicts["incorrect"], item.mistakes[0].count, item.mistakes[0].diagnosis.kind
(3, 2, 2, 'missing_term')
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.results import CheckReport

__all__ = ["VERDICTS", "MistakeCount", "ItemSummary", "ClassSummary", "summarise"]

VERDICTS = ("correct", "follow_through", "partial", "incorrect", "invalid")
# What one student wrote, not the mistake itself: left out so that students who made the
# same mistake are counted together.
_WRITTEN = frozenset({"message", "position", "excerpt", "got", "seconds", "known", "count"})


@dataclass(frozen=True)
class MistakeCount:
    diagnosis: Diagnosis
    count: int               # students who made it in this item
    joints: tuple = ()       # the exercise's joint variables (c₂, s₂ notation)


@dataclass(frozen=True)
class ItemSummary:
    exercise: str
    item: str
    total: int                           # students who answered the item
    verdicts: dict[str, int]             # every verdict of VERDICTS, in that order
    mistakes: tuple[MistakeCount, ...]   # most frequent first


@dataclass(frozen=True)
class ClassSummary:
    students: int
    items: tuple[ItemSummary, ...]


def _hashable(value: Any) -> Any:
    if isinstance(value, dict):
        return tuple(sorted((k, _hashable(v)) for k, v in value.items()))
    if isinstance(value, (list, tuple)):
        return tuple(_hashable(v) for v in value)
    try:
        hash(value)
    except TypeError:
        return repr(value)
    return value


def _mistake(diagnosis: Diagnosis) -> Diagnosis:
    """The diagnosis without what the student wrote (``got``, a parse error's text...)."""
    return replace(diagnosis, data={k: v for k, v in diagnosis.data.items() if k not in _WRITTEN})


def summarise(report: CheckReport) -> ClassSummary:
    """Verdict counts and shared mistakes per item (see the module docstring)."""
    order: list[tuple[str, str]] = []
    verdicts: dict[tuple[str, str], dict[str, int]] = {}
    totals: dict[tuple[str, str], int] = {}
    mistakes: dict[tuple[str, str], dict[Any, list]] = {}
    for student in report.students:
        for item in student.items:
            where = (item.exercise, item.item)
            if where not in verdicts:
                order.append(where)
                verdicts[where] = dict.fromkeys(VERDICTS, 0)
                totals[where] = 0
                mistakes[where] = {}
            totals[where] += 1
            verdicts[where][item.verdict] = verdicts[where].get(item.verdict, 0) + 1
            seen = set()
            for diagnosis in item.diagnoses:
                mistake = _mistake(diagnosis)
                key = (mistake.kind, _hashable(mistake.terms), mistake.entry, _hashable(mistake.data))
                if key in seen:           # one student counts once per mistake
                    continue
                seen.add(key)
                entry = mistakes[where].setdefault(key, [mistake, 0, item.joints])
                entry[1] += 1
    items = []
    for where in order:
        found = sorted(mistakes[where].values(), key=lambda entry: -entry[1])   # stable: first seen first
        items.append(ItemSummary(where[0], where[1], totals[where], verdicts[where],
                                 tuple(MistakeCount(d, n, tuple(j)) for d, n, j in found)))
    return ClassSummary(len(report.students), tuple(items))
