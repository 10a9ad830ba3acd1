"""Copy detection for ``check --variants``: an answer wrong for its author but right for
another student's numbers.

In: a :class:`~.results.CheckReport` graded against each student's own keys, and those keys
(:class:`~.variant_keys.VariantKeys`). Out: the report with a ``matches_variant`` diagnosis
on each such item (its data name the other student) and the list of :class:`CopyFinding`
(for the summary line and the gradebook column). Only ``numeric.<path>`` items are compared
(a symbolic answer is the same for everyone); the other student's key must differ from the
author's, and the answer is judged against it exactly as it was graded
(:func:`~.numeric.judge_numeric`, the same tolerance). Only answers that are not right are
compared, and each is read once into numbers first: a key more than :data:`NEAR` away (relative)
is passed over without judging, so a class of 100 costs well under a second.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Mapping

import numpy as np

from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.checking.numeric import judge_numeric
from robodyn.solvers.checking.results import CheckReport, Settings
from robodyn.solvers.checking.targets import resolve

__all__ = ["CopyFinding", "detect_copies", "COPY_DIAGNOSIS"]

COPY_DIAGNOSIS = "matches_variant"
NEAR = 0.05    # far looser than any grading tolerance: only a pre-selection, judge_numeric decides


@dataclass(frozen=True)
class CopyFinding:
    student: str          # the author of the answer
    other: str            # the student whose numbers it fits
    exercise: str
    item: str


def _values(target) -> np.ndarray | None:
    try:
        value = target.value
        entries = list(value) if hasattr(value, "shape") else [value]
        return np.array([complex(e) for e in entries])
    except (TypeError, ValueError):
        return None


class _ItemValues:
    """Every student's key values of one item, read once (students x entries)."""

    def __init__(self, students: Mapping[str, Mapping[str, AnswerKey]]):
        self._students = students
        self._found: dict[tuple[str, str], tuple[list[str], np.ndarray | None]] = {}

    def of(self, exercise: str, item: str) -> tuple[list[str], np.ndarray | None]:
        if (exercise, item) not in self._found:
            ids, rows = [], []
            for student, keys in self._students.items():
                key = keys.get(exercise)
                target = resolve(key, item) if key is not None else None
                values = _values(target) if target is not None else None
                if values is not None:
                    ids.append(student)
                    rows.append(values)
            table = np.vstack(rows) if rows and len({r.shape for r in rows}) == 1 else None
            self._found[exercise, item] = (ids, table)
        return self._found[exercise, item]


def detect_copies(report: CheckReport, students: Mapping[str, Mapping[str, AnswerKey]],
                  settings: Settings = Settings()) -> tuple[CheckReport, list[CopyFinding]]:
    findings: list[CopyFinding] = []
    graded = []
    table = _ItemValues(students)
    for student in report.students:
        items = []
        for item in student.items:
            others = [] if item.verdict == "correct" or not item.item.startswith("numeric.") \
                else _fitting(student.id, item, students, table, settings)
            for other in others:
                findings.append(CopyFinding(student.id, other, item.exercise, item.item))
            if others:
                item = replace(item, diagnoses=item.diagnoses + (Diagnosis(
                    COPY_DIAGNOSIS, data={"other": ", ".join(others)}),))
            items.append(item)
        graded.append(replace(student, items=tuple(items)))
    return replace(report, students=tuple(graded)), findings


def _answer_numbers(key: AnswerKey, target, text: str) -> np.ndarray | None:
    """The answer's numbers in the key's units, read as judge_numeric reads them; None when
    it cannot be read that way (then every key is judged)."""
    from robodyn.solvers.checking.numeric import split_unit
    from robodyn.solvers.expressions.parser import parse_expression
    from robodyn.solvers.expressions.units import parse_unit, unit_factor
    try:
        number_text, unit = split_unit(text)
        scale = 1.0
        if unit:
            scale = float(parse_unit(unit)[0] / unit_factor(target.quantity, key.units))
        parsed = parse_expression(number_text, {})
        entries = list(parsed) if hasattr(parsed, "shape") else [parsed]
        return np.array([complex(e) * scale for e in entries])
    except Exception:  # noqa: BLE001 - a pre-selection only
        return None


def _fitting(author: str, item, students, table: _ItemValues, settings: Settings) -> list[str]:
    """The other students whose key this (wrong) answer is right for."""
    own_key = students.get(author, {}).get(item.exercise)
    own_target = resolve(own_key, item.item) if own_key is not None else None
    ids, values = table.of(item.exercise, item.item)
    if own_target is None or values is None or author not in ids:
        return []
    own = values[ids.index(author)]
    answer = _answer_numbers(own_key, own_target, item.answer)
    scale = np.maximum(np.abs(values), 1e-300)
    same = np.all(np.abs(values - own) <= 1e-12 * scale, axis=1)   # the author's numbers: no evidence
    near = np.ones(len(ids), dtype=bool) if answer is None or answer.shape != own.shape \
        else np.all(np.abs(values - answer) <= NEAR * scale, axis=1)
    found = []
    for index in np.flatnonzero(near & ~same):
        other = ids[index]
        key = students[other][item.exercise]
        try:
            verdict = judge_numeric(key, resolve(key, item.item), item.answer, settings)[0]
        except Exception:  # noqa: BLE001 - an answer that cannot be read fits nobody
            return found
        if verdict == "correct":
            found.append(other)
    return found
