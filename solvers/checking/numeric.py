"""Answers of ``numeric.<path>``: numbers, with an optional unit, within a relative tolerance.

``"2827.43 g"`` is split into the number and its unit (:func:`split_unit`), the unit
converted to the exercise's result units, and each number compared with the key's within
the item's relative tolerance (:func:`tolerance_of`: the exercise's ``tolerance`` for the
item, or for the whole exercise, else ``Settings.numeric_tolerance``, 1e-3). A number that
is not finite once evaluated (``1e400``, ``exp(1000)``) makes the answer ``invalid``. A wrong
answer whose numbers, as written, are the key's in the key's unit has only its unit wrong
(``2.83 g`` for 2.83 kg), and the feedback says so
(:func:`~robodyn.solvers.checking.diagnosis.diagnose_numbers`).

>>> split_unit("7.0686e6 g*mm^2")
('7.0686e6', 'g*mm^2')
"""

from __future__ import annotations

import re

import numpy as np
import sympy as sp

from robodyn.solvers.checking import diagnosis as fb
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.judge import as_shape
from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.checking.results import Settings
from robodyn.solvers.checking.targets import Target
from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.parser import parse_expression
from robodyn.solvers.expressions.units import DIMENSIONS, parse_unit, unit_factor, unit_of

__all__ = ["split_unit", "judge_numeric", "tolerance_of"]

_UNIT_TAIL = re.compile(r"(?:^|(?<=[\s\d\])}]))((?:[A-Za-z]+(?:\s*(?:\^|\*\*)\s*-?\d+|[²³])?)"
                        r"(?:\s*[*/·.]?\s*[A-Za-z]+(?:\s*(?:\^|\*\*)\s*-?\d+|[²³])?)*)\s*$")


def split_unit(text: str) -> tuple[str, str]:
    """``"7.0686e6 g*mm^2"`` -> ``("7.0686e6", "g*mm^2")``; no unit -> ``(text, "")``."""
    match = _UNIT_TAIL.search(text.strip())
    if not match or not match.group(1):
        return text, ""
    candidate = re.sub(r"(?<=[A-Za-z0-9²³])\s+(?=[A-Za-z])", "*", match.group(1).strip())
    try:
        parse_unit(candidate)
    except ExpressionError:
        return text, ""
    return text.strip()[: match.start(1)].strip(), candidate


def _number(value: sp.Expr) -> complex:
    try:
        return complex(value)
    except (OverflowError, TypeError, ValueError, ZeroDivisionError):
        return complex(np.nan)


def tolerance_of(key: AnswerKey, target: Target, settings: Settings) -> float:
    """The relative tolerance of one numeric item: the exercise's for the item path, then for
    the whole result (``numeric.inertia.1`` for ``numeric.inertia.1.2.2``), then for the
    exercise, else the settings' default."""
    for path in (target.path, target.base):
        if path in key.item_tolerances:
            return key.item_tolerances[path]
    return key.tolerance if key.tolerance is not None else settings.numeric_tolerance


def judge_numeric(key: AnswerKey, target: Target, text: str, settings: Settings):
    """Numbers (optionally with a unit) against ``numeric.<path>`` within the tolerance."""
    number_text, unit = split_unit(text)
    scale = sp.Integer(1)
    key_unit = ""
    if unit:
        factor, dimension = parse_unit(unit)
        quantity = target.quantity
        if quantity is None:
            raise ExpressionError("no unit is expected in this answer", text, len(number_text))
        if dimension != DIMENSIONS[quantity]:
            raise ExpressionError(f"{unit!r} is not a unit of {quantity}", text, len(number_text) + 1)
        scale = factor / unit_factor(quantity, key.units)
        key_unit = unit_of(quantity, key.units)
    parsed = parse_expression(number_text, {})
    expected = target.value
    if isinstance(expected, sp.MatrixBase):
        answer = as_shape(parsed, expected.shape)
        if answer is None:
            return "incorrect", 0.0, [fb.shape_diagnosis(parsed, expected)], []
        written = [_number(a) for a in answer]
    else:
        if isinstance(parsed, sp.MatrixBase):
            return "incorrect", 0.0, [fb.shape_diagnosis(parsed, expected)], []
        written = [_number(parsed)]
    values = [v * complex(scale) for v in written]
    if not all(np.isfinite(v.real) and np.isfinite(v.imag) for v in values):
        return "invalid", 0.0, [Diagnosis("not_finite")], []
    wanted = [complex(k) for k in (expected if isinstance(expected, sp.MatrixBase) else [expected])]
    largest = max((abs(k) for k in wanted), default=0.0)
    tolerance = tolerance_of(key, target, settings)
    right = [abs(a - k) <= tolerance * max(abs(k), 1e-6 * largest) for a, k in zip(values, wanted)]
    fraction = sum(right) / len(right)
    if all(right):
        return "correct", 1.0, [], []
    verdict = "partial" if any(right) else "incorrect"
    as_written = fb.WrittenUnit(tuple(written), unit, key_unit) if scale != 1 else None
    return verdict, fraction, fb.diagnose_numbers(values, wanted, right, target, tolerance, as_written), []
