"""What a variant may vary, in which kind of unit, and whether each value keeps the exercise
physical. Used by :mod:`.spec` while the exercise file is read (so ``validate`` reports it).

- :func:`known_parameters`: the names a ``variants:`` block may give (a body's symbols, a
  robot's parameters: never the joint variables).
- :func:`expected_dimensions`: the kind of a parameter where the file says it (a symbol that
  is a body's dimension, mass or density; a link's mass, length, centre of mass or inertia;
  the unit of its own ``values`` entry).
- :func:`check_choices`: every value of every parameter, the others at the exercise's own
  values (or their first choice): sizes, masses, densities and inertias positive (a robot's
  may be 0, as in its ``values``), a tube's wall and a custom region not empty.
"""

from __future__ import annotations

from itertools import islice, product
from typing import Mapping

import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.expressions.units import unit_dimension

__all__ = ["known_parameters", "expected_dimensions", "base_subs", "check_choices"]

_LENGTH, _MASS, _DENSITY, _INERTIA = (0, 1, 0, 0), (1, 0, 0, 0), (1, -3, 0, 0), (1, 2, 0, 0)


def _names(*exprs) -> set[str]:
    found: set[str] = set()
    for expr in exprs:
        found |= {s.name for s in getattr(expr, "free_symbols", ())}
    return found


def _body_names(body: m.Body) -> set[str]:
    coordinates = {b[0].name for b in body.region.bounds} if body.region else set()
    names = _names(body.mass, body.density, *body.dimensions.values())
    if body.region:
        names |= _names(*(e for _, low, high in body.region.bounds for e in (low, high)))
    for part in body.parts:
        names |= _body_names(part.body) | _names(part.position, part.attitude)
    return names - coordinates


def known_parameters(problem: m.Problem) -> set[str]:
    if isinstance(problem, m.BodyProblem):
        return _body_names(problem.body)
    from robodyn.solvers.exercise.robot_values import robot_parameters
    return robot_parameters(problem.robot)


def _direct(kind: tuple, *exprs) -> dict[str, tuple]:
    return {expr.name: kind for expr in exprs if isinstance(expr, sp.Symbol)}


def _body_kinds(body: m.Body) -> dict[str, tuple]:
    kinds = {**_direct(_LENGTH, *body.dimensions.values()), **_direct(_MASS, body.mass),
             **_direct(_DENSITY, body.density)}
    for part in body.parts:
        kinds.update(_body_kinds(part.body))
    return kinds


def expected_dimensions(problem: m.Problem) -> dict[str, tuple]:
    """``{parameter: (mass, length, time, angle) exponents}`` where the file fixes the kind."""
    if isinstance(problem, m.BodyProblem):
        kinds = _body_kinds(problem.body)
        for symbol, quantity in problem.values.items():
            if quantity.unit:
                kinds[symbol.name] = unit_dimension(quantity.unit)[1]
        return kinds
    kinds = {}
    robot = problem.robot
    for link in robot.links:
        kinds.update(_direct(_LENGTH, link.a, *link.com))
        if link.joint == "revolute":
            kinds.update(_direct(_LENGTH, link.d))
        kinds.update(_direct(_MASS, link.mass))
        kinds.update(_direct(_INERTIA, *link.inertia))
    if robot.tool is not None:
        kinds.update(_direct(_LENGTH, robot.tool.a, robot.tool.d))
    return kinds


def base_subs(problem: m.Problem) -> dict[sp.Symbol, sp.Expr]:
    """The exercise's own ``values`` in SI."""
    if isinstance(problem, m.BodyProblem):
        return {symbol: quantity.si for symbol, quantity in problem.values.items()}
    return dict(problem.values)


def check_choices(r: FieldReader, problem: m.Problem, spec) -> None:
    """Each value of each parameter, with the others at a combination that meets the
    constraints (the exercise's values, or their first choices, without constraints); a value
    that no combination lets be drawn is not checked."""
    base = base_subs(problem)
    symbols = {p.name: r.symbol(p.name) for p in spec.parameters}
    typical = {symbols[p.name]: base.get(symbols[p.name], p.choices[0].si) for p in spec.parameters}
    for parameter in spec.parameters:
        symbol = symbols[parameter.name]
        for index, choice in enumerate(parameter.choices):
            path = _path(r, parameter.name, index)
            if symbol.is_positive and (choice.si < 0 or choice.si == 0 and isinstance(problem, m.BodyProblem)):
                raise r.error(path, f"{parameter.name} = {choice.text} is not positive, but "
                                    f"{parameter.name} is a size, mass, density or inertia",
                              hint="give values greater than 0")
            subs = {**base, **typical, symbol: choice.si}
            if spec.constraints:
                subs = _meeting(spec, symbols, base, parameter.name, choice)
                if subs is None:
                    continue
            if isinstance(problem, m.BodyProblem):
                _check_body(r, path, problem.body, subs, f"with {parameter.name} = {choice.text}")


def _meeting(spec, symbols: dict, base: dict, name: str, choice, tries: int = 500) -> dict | None:
    """A substitution with ``name`` = ``choice`` that meets the constraints, or None."""
    others = [p for p in spec.parameters if p.name != name]
    for combination in islice(product(*(p.choices for p in others)), tries):
        subs = {**base, symbols[name]: choice.si,
                **{symbols[p.name]: c.si for p, c in zip(others, combination)}}
        if all(constraint.holds(subs) for constraint in spec.constraints):
            return subs
    return None


def _path(r: FieldReader, name: str, index: int) -> tuple:
    path = ("variants", name)
    return path + (index,) if isinstance(r.get(path), list) else path


def _check_body(r: FieldReader, path: tuple, body: m.Body, subs: Mapping, what: str) -> None:
    from robodyn.solvers.exercise.body_checks import check_at_values
    bodies = [body] + [part.body for part in body.parts]
    try:
        for each in bodies:
            if each.shape != "composite":
                check_at_values(r, ("body",), each, subs)
    except ExerciseError as error:
        raise r.error(path, f"{what} the body is unphysical: {error.message}",
                      hint="narrow the range, or add a constraint between the parameters") from None
