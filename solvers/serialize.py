"""Solution -> plain JSON-ready data, as the JSON contract fixes it (docs/json-output.md).

Expressions become strings in sympy syntax (``sympy.sympify``-able with the exercise's
names), matrices nested lists (a column vector a flat list), frames dicts, booleans stay
booleans. Numeric results are JSON numbers.
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from robodyn.solvers.exercise.model import RobotProblem, Text
from robodyn.solvers.steps import Solution

__all__ = ["solution_to_data", "expression_text"]


def expression_text(expr: sp.Basic) -> str:
    """sympy's own syntax for an expression, e.g. ``m*R**2/2``."""
    return sp.sstr(expr, order="none")


def _value(value: Any, numeric: bool) -> Any:
    if isinstance(value, bool):
        return value
    if isinstance(value, dict) or hasattr(value, "items"):
        return {str(k): _value(v, numeric) for k, v in value.items()}
    if isinstance(value, Text):
        return {"es": value.es, "en": value.en}
    if isinstance(value, sp.MatrixBase):
        if value.shape[1] == 1:
            return [_value(v, numeric) for v in value]
        return [[_value(v, numeric) for v in value.row(i)] for i in range(value.rows)]
    if isinstance(value, (list, tuple)):
        return [_value(v, numeric) for v in value]
    if numeric and isinstance(value, sp.Basic) and value.is_number:
        number = complex(value.evalf(15)) if not value.is_real else float(value.evalf(15))
        return number
    if isinstance(value, sp.Basic):
        return expression_text(value)
    return value


def solution_to_data(solution: Solution) -> dict[str, Any]:
    """The JSON object of ``robodyn solve --format json``."""
    exercise = solution.exercise
    data: dict[str, Any] = {"id": exercise.id, "kind": exercise.kind}
    if isinstance(exercise.problem, RobotProblem):
        data["joints"] = [
            {"q": link.q.name, "qd": link.qd.name, "qdd": link.qdd.name, "type": link.joint}
            for link in exercise.problem.robot.links
        ]
    data["results"] = _value(dict(solution.results), numeric=False)
    data["numeric"] = _value(dict(solution.numeric), numeric=True)
    return data
