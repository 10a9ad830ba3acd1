"""Solution -> plain JSON-ready data, as the JSON contract fixes it (docs/json-output.md).

Expressions become strings in sympy syntax (``sympy.sympify``-able with the exercise's
names), matrices nested lists (a column vector a flat list), frames dicts, booleans stay
booleans. A numeric result whose every entry is a number is JSON numbers (doubles as close
as a double gets, always finite: a numeric result that overflows a double is an
:class:`ExerciseError` naming the exercise file and the result, never ``Infinity`` or
``NaN``); one with an entry that still depends on symbols (a joint variable) is strings in
every entry, exact, so that a matrix is never numbers and strings mixed. ``numeric_units``
gives the unit of each number (:mod:`robodyn.solvers.numeric_units`).

A robot's object says its ``form`` (``readable`` or ``cse``); in the CSE form the
quantities are carried by their temporaries alone (``"expanded": false``,
:mod:`robodyn.solvers.compact_results`) unless ``expand=True`` adds the full expressions.
"""

from __future__ import annotations

import math
from typing import Any

import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.model import RobotProblem, Text
from robodyn.solvers.numeric_units import numeric_units
from robodyn.solvers.steps import Solution

__all__ = ["solution_to_data", "expression_text"]


class _NotFinite(Exception):
    def __init__(self, path: tuple):
        super().__init__(path)
        self.path = path


def expression_text(expr: sp.Basic) -> str:
    """sympy's own syntax for an expression, e.g. ``m*R**2/2``."""
    return sp.sstr(expr, order="none")


def _value(value: Any, numeric: bool, path: tuple, printed: dict | None = None) -> Any:
    """``value`` as JSON data. ``printed`` ({id: (expression, text)}) keeps the text of each
    expression object already written: the compact JSON has most temporaries twice, in
    ``results.cse`` and, where no value entered them, the very same objects in ``numeric.cse``."""
    printed = {} if printed is None else printed
    if isinstance(value, bool):
        return value
    if isinstance(value, dict) or hasattr(value, "items"):
        return {str(k): _value(v, numeric, path + (str(k),), printed) for k, v in value.items()}
    if isinstance(value, Text):
        return {"es": value.es, "en": value.en}
    if isinstance(value, sp.MatrixBase):
        numeric = numeric and all(_is_number(entry) for entry in value)
        if value.shape[1] == 1:
            return [_value(v, numeric, path + (i,), printed) for i, v in enumerate(value)]
        return [[_value(v, numeric, path + (i, j), printed) for j, v in enumerate(value.row(i))]
                for i in range(value.rows)]
    if isinstance(value, (list, tuple)):
        numeric = numeric and all(_is_number(entry) for entry in value)
        return [_value(v, numeric, path + (i,), printed) for i, v in enumerate(value)]
    if numeric and isinstance(value, sp.Basic) and value.is_number:
        # 17 digits (60 bits) then float(): the double nearest the value, not a 15-digit one
        number = complex(value.evalf(17)) if not value.is_real else float(value.evalf(17))
        return _finite(number, path)
    if isinstance(value, sp.Basic):
        # by identity, never by ==: sympy has 2*x == 2.0*x, which print differently
        known = printed.get(id(value))
        if known is None or known[0] is not value:
            known = printed[id(value)] = (value, expression_text(value))
        return known[1]
    if isinstance(value, (float, complex)):
        return _finite(value, path)
    return value


def _is_number(entry: Any) -> bool:
    if isinstance(entry, sp.Basic):
        return bool(entry.is_number)
    return isinstance(entry, (int, float, complex)) and not isinstance(entry, bool)


def _finite(number: float | complex, path: tuple) -> float | complex:
    parts = (number.real, number.imag) if isinstance(number, complex) else (number,)
    if not all(math.isfinite(part) for part in parts):
        raise _NotFinite(path)
    return number


def _where(path: tuple) -> str:
    text = ""
    for part in path:
        text += f"[{part + 1}]" if isinstance(part, int) else ("." if text else "") + part
    return text


def solution_to_data(solution: Solution, *, expand: bool = False) -> dict[str, Any]:
    """The JSON object of ``robodyn solve --format json`` (``--expand``: ``expand=True``)."""
    from robodyn.solvers.compact_results import compact_numeric, compact_results, is_cse

    exercise = solution.exercise
    cse = is_cse(solution)
    compact = cse and not expand
    results = compact_results(solution) if compact else dict(solution.results)
    numeric = compact_numeric(solution) if compact else dict(solution.numeric)
    data: dict[str, Any] = {"id": exercise.id, "kind": exercise.kind}
    if isinstance(exercise.problem, RobotProblem):
        data["joints"] = [
            {"q": link.q.name, "qd": link.qd.name, "qdd": link.qdd.name, "type": link.joint}
            for link in exercise.problem.robot.links
        ]
    try:
        printed: dict = {}
        data["results"] = _value(results, False, ("results",), printed)
        data["numeric"] = _value(numeric, True, ("numeric",), printed)
        # the units of every quantity, compact or not (numeric.cse's outputs have them)
        data["numeric_units"] = numeric_units(exercise, solution.numeric)
    except _NotFinite as error:
        raise ExerciseError("values", f"the numeric result {_where(error.path)} is not finite "
                                      "(it overflows a double)", file=str(exercise.source) if exercise.source else None,
                            hint="use smaller values, or units that keep the numbers moderate") from None
    if isinstance(exercise.problem, RobotProblem):
        data["form"] = "cse" if cse else "readable"
        if cse:
            data["expanded"] = not compact
    return data
