"""A robot's symbols: every one it uses, the ones results are grouped by, values put in.

In: a :class:`~robodyn.solvers.exercise.model.Robot` and an exercise's ``values``
({symbol: number}, matched by symbol *name*: the file's symbols and the model's may be
different objects with the same name). Out:

- :func:`robot_symbols` -- every symbol the robot uses (joint variables and their rates,
  DH rows, tool, inertial data, gravity, tool wrench): what a generated name must avoid;
- :func:`grouping_symbols` -- masses, inertias and gravity, by which results are factored;
- :func:`by_name` and :func:`substitute` -- the one substitution of values by name, used
  for the readable path's numeric results and for the fast path's baked-in robot;
- :func:`exact_values`, :func:`exact` and :func:`substituted_robot` -- the fast path's
  version, which makes every float an exact Rational first (0.4318 -> 2159/5000).
"""

from __future__ import annotations

from dataclasses import fields, is_dataclass, replace
from typing import Mapping

import sympy as sp

from robodyn.solvers.exercise.model import Robot

__all__ = ["robot_symbols", "grouping_symbols", "by_name", "substitute", "exact",
           "exact_values", "substituted_robot"]


def _symbols(part) -> set:
    return set(getattr(part, "free_symbols", ()))   # a hand-built model may hold Python numbers


def robot_symbols(robot: Robot) -> set[sp.Symbol]:
    """Every symbol of ``robot``: q, q̇, q̈, DH rows, tool, masses, centres, inertias, g,
    wrench, friction and motor coefficients."""
    symbols = set(robot.q) | set(robot.qd) | set(robot.qdd)
    symbols |= _symbols(robot.gravity) | _symbols(robot.tool_force) | _symbols(robot.tool_moment)
    for link in robot.links:
        for part in (link.alpha, link.a, link.d, link.theta, link.mass, link.com, link.inertia):
            symbols |= _symbols(part)
        for drive in (link.friction, link.motor):
            if drive is not None:
                for f in fields(drive):
                    symbols |= _symbols(getattr(drive, f.name))
    if robot.tool is not None:
        for part in (robot.tool.alpha, robot.tool.a, robot.tool.d, robot.tool.theta):
            symbols |= _symbols(part)
    return symbols


def grouping_symbols(robot: Robot) -> frozenset:
    """Masses, inertias and gravity symbols: results are grouped by them when factored."""
    symbols = set(robot.gravity.free_symbols)
    for link in robot.links:
        symbols |= link.mass.free_symbols | link.inertia.free_symbols
    return frozenset(symbols)


def by_name(values: Mapping) -> dict[str, sp.Expr]:
    """``values`` keyed by symbol name."""
    return {getattr(k, "name", str(k)): v for k, v in values.items()}


def substitute(x, named: Mapping[str, sp.Expr]):
    """``x`` (an expression or matrix) with every symbol named in ``named`` replaced.

    >>> a, b = sp.symbols('a b')
    >>> substitute(a + b, {"a": 2})
    b + 2
    """
    mapping = {s: named[s.name] for s in x.free_symbols if s.name in named}
    return x.xreplace(mapping) if mapping else x


def exact_values(values: Mapping[sp.Symbol, object]) -> dict[sp.Symbol, sp.Expr]:
    """``values`` with floats made exact Rationals of their shortest decimal (0.4318 -> 2159/5000)."""
    return {symbol: exact(value) for symbol, value in values.items()}


def exact(value) -> sp.Expr:
    """A number or expression with every float made the Rational of its shortest decimal."""
    if isinstance(value, float):
        return sp.Rational(repr(value))
    value = value if isinstance(value, sp.Basic) else sp.Integer(value)
    floats = {f: sp.Rational(repr(float(f))) for f in value.atoms(sp.Float)}
    return value.xreplace(floats) if floats else value


def substituted_robot(robot: Robot, values: Mapping[sp.Symbol, sp.Expr]) -> Robot:
    """``robot`` with ``values`` put in (matched by name) and every float made exact."""
    named = by_name(exact_values(values))

    def put(x):
        if x is None:
            return None
        if is_dataclass(x):   # a link's friction or motor
            return replace(x, **{f.name: put(getattr(x, f.name)) for f in fields(x)})
        if isinstance(x, (int, float)):   # a Python number in a hand-built model
            x = sp.Integer(x) if isinstance(x, int) else sp.Float(x)
        x = exact(x)
        return substitute(x, named)

    links = tuple(replace(link, **{f.name: put(getattr(link, f.name))
                                   for f in fields(link) if f.name not in ("joint", "q")})
                  for link in robot.links)
    tool = None if robot.tool is None else replace(
        robot.tool, **{f.name: put(getattr(robot.tool, f.name)) for f in fields(robot.tool)})
    return replace(robot, links=links, tool=tool, gravity=put(robot.gravity),
                   tool_force=put(robot.tool_force), tool_moment=put(robot.tool_moment))
