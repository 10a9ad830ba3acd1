"""A robot exercise's numbers: ``values`` (parameters, with units) and ``state`` (q, q̇, q̈).

Called by :mod:`robodyn.solvers.exercise.load_robot`. Every number becomes an exact SI
value. A value is a number (``0.5``), a numeric formula (``pi/2``) or a number with a unit:
the units of :mod:`robodyn.solvers.expressions.units` and their products (``300 mm``,
``2 kg``, ``0.05 kg*m^2``, ``15 N``, ``2 N*m``), angles (``90 deg``, ``1.2 rad``), each optionally
per second or per second squared (``9.81 m/s^2``, ``30 deg/s``). A joint's state is an angle
(revolute; a plain number is radians) or a length (prismatic; a plain number is metres).
"""

from __future__ import annotations

import re

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.expressions.units import parse_quantity, parse_unit, unit_dimension

__all__ = ["robot_values", "robot_state", "robot_parameters"]

_NUMBER = re.compile(r"\s*[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_PER_SECOND = re.compile(r"\s*/\s*s\s*(?:(?:\^|\*\*)\s*(\d)|(²))?\s*$")
_ANGLES = {"deg": sp.pi / 180, "°": sp.pi / 180, "rad": sp.S.One}
_UNITS_HINT = "write e.g. 300 mm, 2 kg, 0.05 kg*m^2, 15 N, 2 N*m, 90 deg or 9.81 m/s^2"
# what each state entry may be measured in: (dimension, power of 1/s)
_STATE_KEYS = (("q", 0), ("qd", 1), ("qdd", 2))


def _unit(text: str) -> tuple[sp.Expr, str, int]:
    """(factor to SI, 'angle' | (mass exp, length exp), power of 1/s) of a unit text."""
    per_second = _PER_SECOND.search(text)
    seconds = 0
    if per_second:
        seconds = int(per_second.group(1) or (2 if per_second.group(2) else 1))
        text = text[:per_second.start()]
    text = text.strip()
    if text in _ANGLES:
        return _ANGLES[text], "angle", seconds
    try:
        factor, dimension = parse_unit(text)
    except ExpressionError:   # forces, torques and the like (15 N, 2 N*m, 0.1 N*m*s): SI factor only
        factor, exponents = unit_dimension(text)
        return factor, exponents, seconds
    return factor, dimension, seconds


def _quantity(r: FieldReader, path: tuple) -> tuple[sp.Expr, object, int | None]:
    """(SI value, dimension or None without a unit, power of 1/s) of one number."""
    raw = r.get(path)
    number = _NUMBER.match(raw) if isinstance(raw, str) else None
    if number and raw[number.end():].strip()[:1].isalpha() or number and "°" in raw[number.end():]:
        try:
            value, _, _ = parse_quantity(number.group(0))
            factor, dimension, seconds = _unit(raw[number.end():])
        except ExpressionError as error:
            raise r.error(path, str(error), hint=_UNITS_HINT) from None
        return value * factor, dimension, seconds
    value = r.expression(path)
    if value.free_symbols:
        raise r.error(path, "a value must be a number, optionally with a unit", hint=_UNITS_HINT)
    return value, None, None


def robot_parameters(robot: m.Robot) -> set[str]:
    """Names of every symbol of ``robot`` except the joint variables."""
    parts = [robot.gravity, robot.tool_force, robot.tool_moment]
    for link in robot.links:
        parts += [link.alpha, link.a, link.d, link.theta, link.mass, link.com, link.inertia]
        if link.friction is not None:
            parts += [link.friction.viscous, link.friction.coulomb]
        if link.motor is not None:
            parts += [link.motor.inertia, link.motor.ratio]
    if robot.tool:
        parts += [robot.tool.alpha, robot.tool.a, robot.tool.d, robot.tool.theta]
    known = set()
    for part in parts:
        known |= {s.name for s in getattr(part, "free_symbols", ())}
    return known - {link.q.name for link in robot.links}


def robot_values(r: FieldReader, robot: m.Robot) -> dict[sp.Symbol, sp.Expr]:
    """``values``: parameter -> exact SI number."""
    p = ("values",)
    values = r.get(p)
    if not isinstance(values, dict):
        raise r.error(p, "expected a mapping symbol: number", hint="e.g. values: {L1: 0.5, m1: 2 kg}")
    known = robot_parameters(robot)
    result = {}
    for name in values:
        vp = p + (name,)
        if str(name) not in known:
            raise r.error(vp, f"no parameter '{name}' in this robot",
                          hint=f"parameters: {', '.join(sorted(known)) or 'none'} (joint variables take their numbers in state)")
        value, _, _ = _quantity(r, vp)
        symbol = r.symbol(str(name))
        if symbol.is_positive and value.is_negative:
            raise r.error(vp, f"{name} = {r.get(vp)} is negative, but {name} is taken as positive "
                              "(a mass, a length, an inertia or a drive coefficient)",
                          hint="give 0 or a positive number, or write the sign into the DH table")
        result[symbol] = value
    return result


def robot_state(r: FieldReader, robot: m.Robot, values: dict) -> m.RobotState:
    """``state: {q: [...], qd: [...], qdd: [...]}``; q̇ and q̈ default to zeros."""
    p = ("state",)
    r.mapping(p, [key for key, _ in _STATE_KEYS], required=("q",))
    missing = sorted(robot_parameters(robot) - {getattr(s, "name", str(s)) for s in values})
    if missing:
        raise r.error(p, f"a state needs a value for every parameter; missing: {', '.join(missing)}",
                      hint="add them to values")
    n = len(robot.links)
    found = {}
    for key, seconds in _STATE_KEYS:
        if not r.has(p + (key,)):
            found[key] = (sp.S.Zero,) * n
            continue
        r.sequence(p + (key,), n)
        entries = []
        for i, link in enumerate(robot.links):
            path = p + (key, i)
            value, dimension, power = _quantity(r, path)
            wanted = "angle" if link.joint == "revolute" else (0, 1)
            if dimension is not None and (dimension != wanted or power != seconds):
                per = {0: "", 1: "/s", 2: "/s^2"}[seconds]
                example = ("deg" if link.joint == "revolute" else "m") + per
                raise r.error(path, f"joint {i + 1} is {link.joint}: this entry is measured in {example}",
                              hint=f"write e.g. 30 {example}" if link.joint == "revolute" else f"write e.g. 0.2 {example}")
            entries.append(value)
        found[key] = tuple(entries)
    return m.RobotState(q=found["q"], qd=found["qd"], qdd=found["qdd"])
