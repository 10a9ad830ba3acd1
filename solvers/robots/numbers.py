"""A robot's results in numbers at a joint state, and the steps of the "Numerical values" section.

In: results (sympy, symbolic in q, q̇, q̈ and the parameters), the exercise's ``values``
({symbol: exact SI number}) and its :class:`~robodyn.solvers.exercise.model.RobotState`.
Out: :func:`at_state` -- the same keys with every parameter and joint variable put in,
each entry a sympy ``Float`` of full double precision (booleans stay booleans, the CSE
form's temporaries are not results); :func:`state_steps` -- the state, then M, C, G and the
extra terms, then τ, as numbers.
"""

from __future__ import annotations

from typing import Mapping

import sympy as sp

from robodyn.solvers.exercise.model import Robot, RobotState
from robodyn.solvers.expressions.numbers import as_sympy
from robodyn.solvers.robots.symbols import by_name
from robodyn.solvers.steps import Step, section

__all__ = ["state_mapping", "at_state", "number", "state_steps", "NUMERIC_ORDER"]

#: the results the "Numerical values" section shows, in order
NUMERIC_ORDER = ("M", "M_motor", "C", "G", "friction", "tool_wrench_torque", "tau")


def state_mapping(robot: Robot, values: Mapping, state: RobotState) -> dict[str, sp.Expr]:
    """{symbol name: exact value} of every parameter and of q, q̇, q̈ at ``state``."""
    named = dict(by_name(values))
    for symbols, numbers in ((robot.q, state.q), (robot.qd, state.qd), (robot.qdd, state.qdd)):
        named.update({s.name: v for s, v in zip(symbols, numbers)})
    return named


def number(expr, named: Mapping[str, sp.Expr]) -> sp.Float:
    """``expr`` with ``named`` put in, as a double-precision Float (exact until the end)."""
    expr = as_sympy(expr)   # a result (sympy or a plain number), never text
    mapping = {s: named[s.name] for s in expr.free_symbols if s.name in named}
    value = sp.N(expr.xreplace(mapping), 30)
    if value.free_symbols or not value.is_real:
        raise ValueError(f"not a number at the state: {value}")
    return sp.Float(float(value))


def at_state(results: Mapping, named: Mapping[str, sp.Expr]) -> dict:
    """Every result (but the CSE form) in numbers at the state."""
    def put(x):
        if isinstance(x, bool) or x in (sp.true, sp.false):
            return x
        if isinstance(x, Mapping):
            return {k: put(v) for k, v in x.items()}
        if isinstance(x, sp.MatrixBase):
            return sp.ImmutableMatrix(x.rows, x.cols, [number(e, named) for e in x])
        return number(x, named)

    return {key: put(value) for key, value in results.items() if key != "cse"}


def state_steps(robot: Robot, state: RobotState, numeric: Mapping) -> list[Step]:
    """The section: q, q̇, q̈ as given (exact), then the numeric results there."""
    steps = [section("robot.numeric")]
    for key, entries in (("q", state.q), ("qd", state.qd), ("qdd", state.qdd)):
        steps.append(Step(f"robot.numeric.state.{key}", {}, (sp.ImmutableMatrix(entries),)))
    for key in NUMERIC_ORDER:
        if key in numeric:
            steps.append(Step(f"robot.numeric.{key}", {}, (numeric[key],)))
    return steps
