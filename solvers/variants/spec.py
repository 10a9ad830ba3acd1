"""The ``variants:`` and ``constraints:`` blocks of an exercise file -> a :class:`VariantSpec`.

In: the exercise's :class:`~robodyn.solvers.exercise.field_reader.FieldReader` and its
problem (already read). Out: the parameters that vary, each with its finite list of
:class:`~.quantities.Choice` values, and the constraints between them, parsed with robodyn's
own parser (never ``sympify``/``eval``). Every problem is a located ExerciseError: an
unknown parameter, a unit of the wrong kind (a length range for a mass), ``step <= 0``,
``from > to``, an empty list, a value that makes the body or robot unphysical (checked by
:mod:`.physical`), a constraint that names an unknown symbol or that no combination meets.

    variants:
      R: {from: 80 mm, to: 120 mm, step: 5 mm}
      m: [1 kg, 1.5 kg, 2 kg]
    constraints: ["R < h"]
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from itertools import islice, product
from typing import TYPE_CHECKING, Mapping

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.parser import parse_expression
from robodyn.solvers.variants.quantities import (
    DIMENSION_NAMES, Choice, choice_of, read_choice, unit_factor_of,
)

__all__ = ["VariantSpec", "Parameter", "Constraint", "read_variants", "VARIANT_KEYS",
           "MAX_CHOICES", "ENUMERATED_COMBINATIONS"]

VARIANT_KEYS = ("variants", "constraints")
MAX_CHOICES = 10_000            # values of one parameter's range
ENUMERATED_COMBINATIONS = 5_000  # combinations tried when checking that constraints can be met
if TYPE_CHECKING:   # the exercise package imports this module while it loads
    from robodyn.solvers.exercise import model as m
    from robodyn.solvers.exercise.field_reader import FieldReader

_OPERATORS = {"<=": sp.Le, ">=": sp.Ge, "<": sp.Lt, ">": sp.Gt}
_COMPARISON = re.compile(r"<=|>=|<|>")
_HINT = "write e.g. R: {from: 80 mm, to: 120 mm, step: 5 mm} or m1: [1 kg, 1.5 kg, 2 kg]"


@dataclass(frozen=True)
class Parameter:
    """A varied parameter: its name and the values it may take (in the order written)."""

    name: str
    choices: tuple[Choice, ...]


@dataclass(frozen=True)
class Constraint:
    """``left op right`` between parameters, as written (``text``) and parsed."""

    text: str
    left: sp.Expr
    operator: str
    right: sp.Expr

    def holds(self, subs: Mapping[sp.Symbol, sp.Expr]) -> bool:
        """Whether the constraint holds at ``subs`` (exact; every symbol must have a value)."""
        left, right = self.left.xreplace(subs), self.right.xreplace(subs)
        return bool(_OPERATORS[self.operator](left, right))


@dataclass(frozen=True)
class VariantSpec:
    """What varies in an exercise. ``drawn``: set on an exercise made for one student
    (:func:`~robodyn.solvers.variants.apply.apply_variant`), the values that student got."""

    parameters: tuple[Parameter, ...]
    constraints: tuple[Constraint, ...] = ()
    drawn: tuple[tuple[str, Choice], ...] | None = None

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)

    def parameter(self, name: str) -> Parameter:
        return next(p for p in self.parameters if p.name == name)


def read_variants(r: FieldReader, problem: m.Problem) -> VariantSpec | None:
    """The spec of an exercise file, or None without ``variants:``."""
    if not r.has(("variants",)):
        if r.has(("constraints",)):
            raise r.error(("constraints",), "constraints need a variants block",
                          hint="add variants: with the parameters the constraints compare")
        return None
    from robodyn.solvers.exercise.model import ConceptProblem
    if isinstance(problem, ConceptProblem):
        raise r.error(("variants",), "a concept exercise has no parameters to vary",
                      hint="variants apply to body and robot exercises")
    from robodyn.solvers.variants.physical import check_choices, known_parameters, expected_dimensions
    known = known_parameters(problem)
    block = r.get(("variants",))
    if not isinstance(block, dict) or not block:
        raise r.error(("variants",), "expected a mapping parameter: range or list", hint=_HINT)
    expected = expected_dimensions(problem)
    parameters = []
    for name in block:
        path = ("variants", name)
        if str(name) not in known:
            raise r.error(path, f"no parameter '{name}' in this exercise",
                          hint=f"parameters: {', '.join(sorted(known)) or 'none'}")
        choices = _choices(r, path)
        _check_dimension(r, path, str(name), choices, expected.get(str(name)))
        parameters.append(Parameter(str(name), choices))
    spec = VariantSpec(tuple(parameters), _constraints(r, problem, known, tuple(parameters)))
    check_choices(r, problem, spec)
    _check_satisfiable(r, problem, spec)
    return spec


def _choices(r: FieldReader, path: tuple) -> tuple[Choice, ...]:
    raw = r.get(path)
    if isinstance(raw, list):
        if not raw:
            raise r.error(path, "the list of values is empty", hint=_HINT)
        choices = tuple(_choice(r, path + (i,)) for i in range(len(raw)))
    elif isinstance(raw, dict):
        r.mapping(path, ("from", "to", "step"), required=("from", "to", "step"))
        start, stop, step = (_choice(r, path + (key,)) for key in ("from", "to", "step"))
        for key, choice in (("to", stop), ("step", step)):
            if choice.dimension != start.dimension:
                raise r.error(path + (key,), f"{choice.text} is not in a unit of the same kind as "
                                             f"'from' ({start.text})", hint=_HINT)
        if not step.si > 0:
            raise r.error(path + ("step",), f"the step must be positive, got {step.text}",
                          hint="give a step greater than 0")
        if start.si > stop.si:
            raise r.error(path, f"the range is empty: from {start.text} is above to {stop.text}",
                          hint="write from: the smaller value, to: the larger")
        count = int(sp.floor((stop.si - start.si) / step.si)) + 1
        if count > MAX_CHOICES:
            raise r.error(path, f"the range has {count} values, more than {MAX_CHOICES}",
                          hint="take a larger step")
        increment = step.si / unit_factor_of(start)   # the step in the unit of 'from'
        choices = tuple(choice_of(start.value + k * increment, start) for k in range(count))
    else:
        raise r.error(path, "expected a range {from: ..., to: ..., step: ...} or a list of values",
                      hint=_HINT)
    return choices


def _choice(r: FieldReader, path: tuple) -> Choice:
    try:
        return read_choice(r.get(path))
    except ExpressionError as error:
        raise r.error(path, str(error), hint=_HINT) from None


def _check_dimension(r: FieldReader, path: tuple, name: str, choices: tuple[Choice, ...],
                     expected: tuple | None) -> None:
    first = choices[0]
    for index, choice in enumerate(choices):
        if choice.dimension != first.dimension:
            where = path + (index,) if isinstance(r.get(path), list) else path
            raise r.error(where, f"{choice.text} is not in a unit of the same kind as {first.text}",
                          hint="give every value of a parameter in units of one kind")
    if expected is not None and first.unit and first.dimension != expected:
        got = DIMENSION_NAMES.get(first.dimension, f"a quantity in {first.unit}")
        want = DIMENSION_NAMES.get(expected, "another kind of quantity")
        raise r.error(path, f"{name} is {want}, but {first.text} is {got}",
                      hint="give the values in a unit of the parameter's kind")


def _constraints(r: FieldReader, problem: m.Problem, known: set[str],
                 parameters: tuple[Parameter, ...]) -> tuple[Constraint, ...]:
    if not r.has(("constraints",)):
        return ()
    items = r.sequence(("constraints",))
    valued = {getattr(s, "name", str(s)) for s in problem.values}
    usable = {p.name for p in parameters} | valued
    symbols = {name: r.symbol(name) for name in known}
    found = []
    for index in range(len(items)):
        path = ("constraints", index)
        text = r.string(path)
        parts = _COMPARISON.split(text)
        operators = _COMPARISON.findall(text)
        if len(operators) != 1:
            raise r.error(path, f"expected one comparison (<, <=, >, >=), got {text!r}",
                          hint='write e.g. "inner_radius < outer_radius"')
        try:
            left, right = (parse_expression(part, symbols) for part in parts)
        except ExpressionError as error:
            raise r.error(path, f"{text!r}: {error}",
                          hint=f"use the exercise's parameters: {', '.join(sorted(known))}") from None
        if isinstance(left, sp.MatrixBase) or isinstance(right, sp.MatrixBase):
            raise r.error(path, "a constraint compares numbers, not vectors or matrices")
        loose = sorted(s.name for s in (left.free_symbols | right.free_symbols) if s.name not in usable)
        if loose:
            raise r.error(path, f"{', '.join(loose)} has no variant nor value",
                          hint="a constraint may use the varied parameters and those in values")
        found.append(Constraint(text, left, operators[0], right))
    return tuple(found)


def _check_satisfiable(r: FieldReader, problem: m.Problem, spec: VariantSpec) -> None:
    """Some combination of the values meets every constraint (the first
    :data:`ENUMERATED_COMBINATIONS` are tried; a larger space is left to the drawing)."""
    if not spec.constraints:
        return
    from robodyn.solvers.variants.physical import base_subs
    base = base_subs(problem)
    symbols = [r.symbol(p.name) for p in spec.parameters]
    total = 1
    for parameter in spec.parameters:
        total *= len(parameter.choices)
    combinations = product(*(p.choices for p in spec.parameters))
    for combination in islice(combinations, ENUMERATED_COMBINATIONS):
        subs = {**base, **{s: c.si for s, c in zip(symbols, combination)}}
        if all(c.holds(subs) for c in spec.constraints):
            return
    if total <= ENUMERATED_COMBINATIONS:
        raise r.error(("constraints",), "no combination of the variants' values meets the constraints "
                                        f"({'; '.join(c.text for c in spec.constraints)})",
                      hint="widen the ranges or relax the constraints")

