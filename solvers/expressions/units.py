"""Units of numeric values and results: ``100 mm``, ``2700 kg/m^3``, ``g*mm^2``, ``N*m``.

A unit is a product of powers of known base units; its dimension is a (mass, length, time,
angle) exponent tuple. Conversion factors are exact rationals (``deg`` is exactly pi/180
rad), so ``100 mm`` is exactly 1/10 m. :func:`parse_unit` keeps the (mass, length) pair of
the body quantities; :func:`unit_dimension` gives the whole tuple.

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

__all__ = ["parse_unit", "unit_dimension", "parse_quantity", "convert", "unit_factor",
           "DIMENSIONS", "KINDS", "SI_UNITS", "unit_of", "MAX_UNIT_EXPONENT"]

_MASS, _LENGTH, _TIME, _ANGLE = (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)
_FORCE = (1, 1, -2, 0)
# factor to SI, and dimension (mass, length, time, angle exponents)
_BASE_UNITS: dict[str, tuple[sympy.Expr, tuple[int, int, int, int]]] = {
    "kg": (Rational(1), _MASS),
    "g": (Rational(1, 1000), _MASS),
    "mg": (Rational(1, 10**6), _MASS),
    "t": (Rational(1000), _MASS),
    "lb": (Rational(45359237, 10**8), _MASS),
    "m": (Rational(1), _LENGTH),
    "dm": (Rational(1, 10), _LENGTH),
    "cm": (Rational(1, 100), _LENGTH),
    "mm": (Rational(1, 1000), _LENGTH),
    "km": (Rational(1000), _LENGTH),
    "in": (Rational(254, 10**4), _LENGTH),
    "ft": (Rational(3048, 10**4), _LENGTH),
    "s": (Rational(1), _TIME),
    "ms": (Rational(1, 1000), _TIME),
    "min": (Rational(60), _TIME),
    "N": (Rational(1), _FORCE),
    "kN": (Rational(1000), _FORCE),
    "mN": (Rational(1, 1000), _FORCE),
    "J": (Rational(1), (1, 2, -2, 0)),
    "rad": (Rational(1), _ANGLE),
    "deg": (sympy.pi / 180, _ANGLE),
}

#: the dimension (mass, length, time, angle) of each kind of quantity an exercise has; the
#: ``*_rate`` kinds are the entries of a robot's C (M's entries per second)
KINDS: dict[str, tuple[int, int, int, int]] = {
    "mass": _MASS, "length": _LENGTH, "density": (1, -3, 0, 0), "inertia": (1, 2, 0, 0),
    "area": (0, 2, 0, 0), "volume": (0, 3, 0, 0), "dimensionless": (0, 0, 0, 0),
    "time": _TIME, "angle": _ANGLE, "force": _FORCE, "torque": (1, 2, -2, 0),
    "mass_length": (1, 1, 0, 0), "inertia_rate": (1, 2, -1, 0),
    "mass_length_rate": (1, 1, -1, 0), "mass_rate": (1, 0, -1, 0), "energy": (1, 2, -2, 0),
}
#: the dimension (mass, length) of each kind of quantity a body exercise has
DIMENSIONS: dict[str, tuple[int, int]] = {
    kind: dimension[:2] for kind, dimension in KINDS.items()
    if dimension[2:] == (0, 0) and dimension[:2] != (1, 1)}
#: the unit of a kind that neither ``units:`` nor the mass and length units fix
SI_UNITS = {"force": "N", "torque": "N*m", "angle": "rad", "time": "s", "energy": "J"}
#: the largest power of a base unit (m^3 for a density; 9 leaves room for unusual ones)
MAX_UNIT_EXPONENT = 9

_TOKEN = re.compile(r"\s*([A-Za-z]+)\s*(?:(?:\^|\*\*)\s*(-?\d+)|([²³]))?\s*")
_SUPERSCRIPTS = {"²": 2, "³": 3}


def parse_unit(text: str) -> tuple[Rational, tuple[int, int]]:
    """Return (factor to SI, (mass exponent, length exponent)) of a unit of mass and length
    such as ``kg/m^3``; a unit with seconds or angles (``N``, ``rad``) is an error here."""
    factor, dimension = unit_dimension(text)
    if dimension[2:] != (0, 0):
        raise ExpressionError(f"{text.strip()!r} is not a unit of mass and length", text, 0)
    return factor, dimension[:2]


def unit_dimension(text: str) -> tuple[sympy.Expr, tuple[int, int, int, int]]:
    """(factor to SI, (mass, length, time, angle) exponents) of a unit such as ``N*m``.

    >>> unit_dimension("rad/s")
    (1, (0, 0, -1, 1))
    """
    factor, exponents = Rational(1), [0, 0, 0, 0]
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
        base_factor, dimension = _BASE_UNITS[name]
        factor *= base_factor ** (sign * exponent)
        for index, power_of_base in enumerate(dimension):
            exponents[index] += sign * exponent * power_of_base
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
    return factor, tuple(exponents)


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
    si = value * unit_dimension(unit)[0] if unit else value
    if abs(value) > MAX_MAGNITUDE or abs(si) > MAX_MAGNITUDE:
        raise too_large
    return value, unit, si


def unit_factor(kind: str, units: dict[str, str]) -> sympy.Expr:
    """SI value of one unit of ``kind`` (mass, length, density, inertia, torque...) in
    ``units``, the unit :func:`unit_of` names."""
    return unit_dimension(unit_of(kind, units))[0]


def convert(si_value: sympy.Expr, kind: str, unit: str | dict[str, str]) -> sympy.Expr:
    """Express an SI value of ``kind`` in ``unit`` (a unit string or a units mapping)."""
    if isinstance(unit, str):
        factor, dimension = unit_dimension(unit)
        if dimension != KINDS[kind]:
            raise ExpressionError(f"{unit!r} is not a unit of {kind}", unit, 0)
    else:
        factor = unit_factor(kind, unit)
    return si_value / factor


def _power(unit: str, exponent: int) -> str:
    return unit if exponent == 1 else f"{unit}^{exponent}"


def unit_of(kind: str, units: dict[str, str]) -> str:
    """The unit string for ``kind`` in ``units``, e.g. ``g*mm^2`` for inertia in g and mm.

    A kind named in ``units`` (``inertia: g*cm^2``, ``torque: N*mm``) is that unit; force,
    torque, angle and time default to ``N``, ``N*m``, ``rad`` and ``s``; every other kind is
    built from the mass and length units (kg and m by default), a rate with ``/s``.

    >>> unit_of("inertia_rate", {"inertia": "g*cm^2"}), unit_of("mass_length", {})
    ('g*cm^2/s', 'kg*m')
    """
    if kind in units:
        return units[kind]
    if kind in SI_UNITS:
        return SI_UNITS[kind]
    if kind.endswith("_rate"):
        return unit_of(kind[: -len("_rate")], units) + "/s"
    mass_exp, length_exp, _, _ = KINDS[kind]
    mass, length = units.get("mass", "kg"), units.get("length", "m")
    numerator = [_power(mass, mass_exp)] if mass_exp else []
    if length_exp > 0:
        numerator.append(_power(length, length_exp))
    text = "*".join(numerator) or "1"
    if length_exp < 0:
        text += "/" + _power(length, -length_exp)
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
