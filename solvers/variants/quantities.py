"""One number with a unit as a variant writes it: ``"95 mm"``, ``1.5 kg``, ``30 deg``.

In: the text (or a YAML number). Out: a :class:`Choice` (the number as written, its unit,
its exact SI value and its dimension) or an :class:`~robodyn.solvers.errors.ExpressionError`.
``Choice.text`` is the form ``variants.json`` and the statements show: the number, a space,
the unit (just the number without one).

>>> read_choice("95 mm").text, read_choice("95 mm").si
('95 mm', 19/200)
>>> read_choice("30 deg").si
pi/6
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.units import parse_quantity, unit_dimension

__all__ = ["Choice", "read_choice", "choice_of", "unit_factor_of", "number_text", "DIMENSION_NAMES"]

#: (mass, length, time, angle) exponents -> the word an error message uses
DIMENSION_NAMES = {(0, 1, 0, 0): "a length", (1, 0, 0, 0): "a mass", (1, -3, 0, 0): "a density",
                   (1, 2, 0, 0): "an inertia", (0, 0, 0, 1): "an angle", (0, 0, 0, 0): "a pure number",
                   (0, 1, -2, 0): "an acceleration", (1, 1, -2, 0): "a force",
                   (1, 2, -2, 0): "a torque"}


@dataclass(frozen=True)
class Choice:
    """One value a parameter may take: ``value`` in ``unit`` (exact), ``si`` its SI value."""

    value: sp.Rational
    unit: str
    si: sp.Expr
    dimension: tuple[int, int, int, int]

    @property
    def text(self) -> str:
        number = number_text(self.value)
        return f"{number} {self.unit}" if self.unit else number


def number_text(value: sp.Rational) -> str:
    """An exact number as a person writes it: ``95``, ``1.5``, ``0.125`` (10 significant digits)."""
    if value.is_Integer:
        return str(int(value))
    text = format(float(value), ".10g")
    return text if "e" in text else text.rstrip("0").rstrip(".")


def _unit(unit: str) -> tuple[sp.Expr, tuple[int, int, int, int]]:
    if unit == "°":
        unit = "deg"
    return unit_dimension(unit)


def read_choice(raw) -> Choice:
    """``"95 mm"`` (or a YAML number) -> a :class:`Choice`."""
    if isinstance(raw, bool) or not isinstance(raw, (int, float, str)):
        raise ExpressionError("expected a number with a unit, e.g. 95 mm", str(raw), 0)
    text = repr(raw) if isinstance(raw, float) else str(raw)
    value, unit, _ = parse_quantity(text.replace("°", " deg"))
    unit = unit.strip()
    if not unit:
        return Choice(value, "", value, (0, 0, 0, 0))
    factor, dimension = _unit(unit)
    return Choice(value, unit, value * factor, dimension)


def unit_factor_of(choice: Choice) -> sp.Expr:
    """The SI value of one unit of ``choice`` (1 without a unit)."""
    return _unit(choice.unit)[0] if choice.unit else sp.S.One


def choice_of(value: sp.Rational, like: Choice) -> Choice:
    """The choice ``value`` in the unit of ``like`` (a range's steps)."""
    return Choice(value, like.unit, value * unit_factor_of(like), like.dimension)
