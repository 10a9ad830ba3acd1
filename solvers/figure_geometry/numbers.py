"""Numbers for a figure: the exercise's ``values`` (SI), joint variables at the given state or
zero, and for every other symbol a fixed size of its own.

The sizes of symbols without a value are distinct and fixed (by the symbol's name, in sorted
order), so a prism with edges a, b, c is drawn with three different edges, and the same file
always gives the same figure.
"""

from __future__ import annotations

from typing import Any, Iterable

import numpy as np
import sympy as sp

__all__ = ["figure_values", "numeric", "numeric_function"]

# distinct sizes for the symbols without a value (cycled with a small growth past the end)
_SIZES = (1.0, 0.72, 0.55, 0.86, 0.64, 0.92, 0.48, 0.8, 0.6, 0.68)


def figure_values(problem, free: Iterable[sp.Symbol] = ()) -> dict[sp.Symbol, float]:
    """symbol -> float: ``values`` (SI), the robot's joints (state or 0), then ``free``'s
    remaining symbols with distinct fixed sizes."""
    values: dict[sp.Symbol, float] = {}
    for symbol, value in getattr(problem, "values", {}).items():
        number = getattr(value, "si", value)
        try:
            values[symbol] = float(number)
        except TypeError:
            continue
    robot = getattr(problem, "robot", None)
    if robot is not None:
        state = getattr(problem, "state", None)
        joints = state.q if state is not None else (0,) * len(robot.q)
        values.update({q: float(value) for q, value in zip(robot.q, joints)})
    missing = sorted({s for s in free if s not in values}, key=lambda s: s.name)
    for index, symbol in enumerate(missing):
        values[symbol] = _SIZES[index % len(_SIZES)] * (1 + 0.05 * (index // len(_SIZES)))
    return values


def numeric(expr: Any, values: dict[sp.Symbol, float]) -> np.ndarray:
    """``expr`` (number, expression or matrix) as floats, with ``values``; a symbol left
    over is 1."""
    if isinstance(expr, (list, tuple)):
        expr = sp.ImmutableMatrix(expr)
    if isinstance(expr, (int, float)):
        return np.array(float(expr))
    expr = expr.subs(values)
    expr = expr.subs({s: 1 for s in expr.free_symbols})
    return np.array(expr.evalf(), dtype=float)


def numeric_function(expr: sp.Expr, variables: tuple[sp.Symbol, ...],
                     values: dict[sp.Symbol, float]):
    """``expr`` with ``values`` substituted, as a numpy function of ``variables`` (built from
    the expression tree by sympy's code printer; the file's text is never evaluated)."""
    expr = sp.Float(expr) if isinstance(expr, (int, float)) else expr
    expr = expr.subs({s: v for s, v in values.items() if s not in variables})
    expr = expr.subs({s: 1 for s in expr.free_symbols if s not in variables})
    function = sp.lambdify(variables, expr, modules="numpy")
    return lambda *arrays: np.broadcast_to(np.asarray(function(*arrays), dtype=float),
                                           np.broadcast(*arrays).shape)
