"""Copy detection for ``check --variants``: an answer wrong for its author but right for
another student's numbers.

In: a :class:`~.results.CheckReport` graded against each student's own keys, and those keys
(:class:`~.variant_keys.VariantKeys`). Out: the report with a ``matches_variant`` diagnosis
on each such item (its data name the other student) and the list of :class:`CopyFinding`
(for the summary line and the gradebook column). Only ``numeric.<path>`` items are compared
(a symbolic answer is the same for everyone); the other student's key must differ from the
author's, and the answer is judged against it exactly as it was graded
(:func:`~.numeric.judge_numeric`, the same tolerance); only answers that are not right are
compared, so a class that mostly answers right costs little (bench/bench_sheets.py).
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


def detect_copies(report: CheckReport, students: Mapping[str, Mapping[str, AnswerKey]],
                  settings: Settings = Settings()) -> tuple[CheckReport, list[CopyFinding]]:
    findings: list[CopyFinding] = []
    graded = []
    for student in report.students:
        items = []
        for item in student.items:
            others = [] if item.verdict == "correct" or not item.item.startswith("numeric.") \
                else _fitting(student.id, item, students, settings)
            for other in others:
                findings.append(CopyFinding(student.id, other, item.exercise, item.item))
            if others:
                item = replace(item, diagnoses=item.diagnoses + (Diagnosis(
                    COPY_DIAGNOSIS, data={"other": ", ".join(others)}),))
            items.append(item)
        graded.append(replace(student, items=tuple(items)))
    return replace(report, students=tuple(graded)), findings


def _fitting(author: str, item, students, settings: Settings) -> list[str]:
    own_keys = students.get(author, {})
    own_key = own_keys.get(item.exercise)
    if own_key is None:
        return []
    own_target = resolve(own_key, item.item)
    own = _values(own_target) if own_target is not None else None
    found = []
    for other, keys in students.items():
        key = keys.get(item.exercise)
        if other == author or key is None:
            continue
        target = resolve(key, item.item)
        values = _values(target) if target is not None else None
        if values is None or own is not None and own.shape == values.shape and np.allclose(values, own, rtol=1e-12, atol=0):
            continue   # the same numbers as the author's: no evidence either way
        try:
            verdict = judge_numeric(key, target, item.answer, settings)[0]
        except Exception:  # noqa: BLE001 - an answer that cannot be read fits nobody
            return found
        if verdict == "correct":
            found.append(other)
    return found
