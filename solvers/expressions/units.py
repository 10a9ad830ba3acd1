"""Units of the numeric values of body exercises: ``100 mm``, ``2700 kg/m^3``, ``g*mm^2``.

A unit is a product of powers of known base units; its dimension is a (mass, length)
exponent pair. Conversion factors are exact rationals, so ``100 mm`` is exactly 1/10 m.

>>> parse_quantity("100 mm")
(100, 'mm', 1/10)
>>> convert(sympy.Rational(1, 10), "length", "mm")
100
"""

from __future__ import annotations

import re

import sympy
from sympy import Rational

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.numbers import MAX_MAGNITUDE

__all__ = ["parse_unit", "parse_quantity", "convert", "unit_factor", "DIMENSIONS",
           "unit_of", "MAX_UNIT_EXPONENT"]

# factor to SI, and dimension (mass exponent, length exponent)
_BASE_UNITS: dict[str, tuple[Rational, tuple[int, int]]] = {
    "kg": (Rational(1), (1, 0)),
    "g": (Rational(1, 1000), (1, 0)),
    "mg": (Rational(1, 10**6), (1, 0)),
    "t": (Rational(1000), (1, 0)),
    "lb": (Rational(45359237, 10**8), (1, 0)),
    "m": (Rational(1), (0, 1)),
    "dm": (Rational(1, 10), (0, 1)),
    "cm": (Rational(1, 100), (0, 1)),
    "mm": (Rational(1, 1000), (0, 1)),
    "km": (Rational(1000), (0, 1)),
    "in": (Rational(254, 10**4), (0, 1)),
    "ft": (Rational(3048, 10**4), (0, 1)),
}

#: the dimension of each kind of quantity a body exercise has
DIMENSIONS: dict[str, tuple[int, int]] = {
    "mass": (1, 0), "length": (0, 1), "density": (1, -3), "inertia": (1, 2),
    "area": (0, 2), "volume": (0, 3), "dimensionless": (0, 0),
}
#: the largest power of a base unit (m^3 for a density; 9 leaves room for unusual ones)
MAX_UNIT_EXPONENT = 9

_TOKEN = re.compile(r"\s*([A-Za-z]+)\s*(?:(?:\^|\*\*)\s*(-?\d+)|([²³]))?\s*")
_SUPERSCRIPTS = {"²": 2, "³": 3}


def parse_unit(text: str) -> tuple[Rational, tuple[int, int]]:
    """Return (factor to SI, (mass exponent, length exponent)) of a unit such as ``kg/m^3``."""
    factor, mass_exp, length_exp = Rational(1), 0, 0
    sign, position = 1, 0
    text = text.strip()
    if not text:
        raise ExpressionError("empty unit", text, 0)
    while position < len(text):
        match = _TOKEN.match(text, position)
        if not match or match.end() == position:
            raise ExpressionError(f"cannot read the unit {text!r}", text, position)
        name, power, superscript = match.groups()
        if name not in _BASE_UNITS:
            known = ", ".join(_BASE_UNITS)
            raise ExpressionError(f"unknown unit {name!r} (known: {known})", text, match.start(1))
        if power and len(power.lstrip("-")) > 2 or power and abs(int(power)) > MAX_UNIT_EXPONENT:
            raise ExpressionError(f"the power {power} of {name} is larger than {MAX_UNIT_EXPONENT}",
                                  text, match.start(2))
        exponent = int(power) if power else _SUPERSCRIPTS.get(superscript, 1)
        base_factor, (dm, dl) = _BASE_UNITS[name]
        factor *= base_factor ** (sign * exponent)
        mass_exp += sign * exponent * dm
        length_exp += sign * exponent * dl
        position = match.end()
        if position < len(text):
            separator = text[position]
            if separator == "/":
                sign = -1
            elif separator in "*·.":
                pass  # a product keeps the side of the slash it is on
            else:
                raise ExpressionError(f"unexpected {separator!r} in the unit {text!r}", text, position)
            position += 1
    return factor, (mass_exp, length_exp)


def parse_quantity(text: str) -> tuple[Rational, str, Rational]:
    """Split ``"100 mm"`` into (value, unit, SI value); the number is read exactly.

    The number and its SI value are at most ``MAX_MAGNITUDE`` (1e40) in magnitude.

    >>> parse_quantity("1e80 km")
    Traceback (most recent call last):
        ...
    robodyn.solvers.errors.ExpressionError: 1e80 km is larger than 1e40 (in SI units) in magnitude at position 1
    """
    match = re.fullmatch(r"\s*([-+]?(?:\d+\.?\d*|\.\d+))(?:[eE]([-+]?\d+))?\s*(.*?)\s*", text)
    if not match:
        raise ExpressionError(f"expected a number and a unit, e.g. '100 mm', got {text!r}", text, 0)
    mantissa, exponent, unit = match.groups()
    too_large = ExpressionError(f"{text.strip()} is larger than 1e40 (in SI units) in magnitude",
                                text, 0)
    if len(mantissa) > 60:
        raise ExpressionError(f"{text.strip()} has too many digits", text, 0)
    if exponent is not None and len(exponent.lstrip("+-")) > 3:
        if exponent.startswith("-"):
            raise ExpressionError(f"{text.strip()} has too many digits", text, 0)
        raise too_large
    value = Rational(mantissa) * Rational(10) ** int(exponent or 0)
    si = value * parse_unit(unit)[0] if unit else value
    if abs(value) > MAX_MAGNITUDE or abs(si) > MAX_MAGNITUDE:
        raise too_large
    return value, unit, si


def unit_factor(kind: str, units: dict[str, str]) -> Rational:
    """SI value of one unit of ``kind`` (mass, length, density, inertia...) in ``units``."""
    mass_exp, length_exp = DIMENSIONS[kind]
    mass_factor, _ = parse_unit(units.get("mass", "kg"))
    length_factor, _ = parse_unit(units.get("length", "m"))
    return mass_factor ** mass_exp * length_factor ** length_exp


def convert(si_value: sympy.Expr, kind: str, unit: str | dict[str, str]) -> sympy.Expr:
    """Express an SI value of ``kind`` in ``unit`` (a unit string or a units mapping)."""
    if isinstance(unit, str):
        factor, dimension = parse_unit(unit)
        if dimension != DIMENSIONS[kind]:
            raise ExpressionError(f"{unit!r} is not a unit of {kind}", unit, 0)
    else:
        factor = unit_factor(kind, unit)
    return si_value / factor


def unit_of(kind: str, units: dict[str, str]) -> str:
    """The unit string for ``kind`` in ``units``, e.g. ``g*mm^2`` for inertia in g and mm."""
    mass = units.get("mass", "kg")
    length = units.get("length", "m")
    mass_exp, length_exp = DIMENSIONS[kind]
    parts = []
    if mass_exp:
        parts.append(mass if mass_exp == 1 else f"{mass}^{mass_exp}")
    if length_exp > 0:
        parts.append(length if length_exp == 1 else f"{length}^{length_exp}")
    text = "*".join(parts)
    if length_exp < 0:
        text += f"/{length}" + (f"^{-length_exp}" if length_exp != -1 else "")
    return text


#: units of an angle written in an exercise file (``90 deg``): the exact factor to radians
ANGLE_UNITS: dict[str, sympy.Expr] = {"rad": sympy.Integer(1), "deg": sympy.pi / 180}
_ANGLE = re.compile(r"^(.*?)\s*(?<![A-Za-z_])(deg|rad|°)\s*$", re.S)


def split_angle(text: str) -> tuple[str, sympy.Expr]:
    """Split ``"30 deg"`` into the formula ``"30"`` and its exact factor to radians (π/180);
    a text without ``deg``/``rad``/``°`` is radians.

    >>> split_angle("30deg"), split_angle("pi/6")
    (('30', pi/180), ('pi/6', 1))
    """
    match = _ANGLE.match(text)
    if not match or not match.group(1):
        return text, ANGLE_UNITS["rad"]
    unit = "deg" if match.group(2) == "°" else match.group(2)
    return match.group(1), ANGLE_UNITS[unit]


__all__ += ["ANGLE_UNITS", "split_angle"]
