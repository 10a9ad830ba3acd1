"""Loading of a body exercise: the body (a shape, or a composite of parts), frames, units, values.

Called by :func:`robodyn.solvers.exercise.loader.load_exercise` once the top-level keys are
read. A shape is read by :mod:`load_shape`, a composite's parts by :mod:`load_parts`; sizes
are marked positive in the symbol roles and checked (:mod:`body_checks`), again at the
``values``, and a composite with removed parts keeps a positive mass. A frame's attitude is
read by :mod:`orientation` (a numeric ``R`` must be a rotation); ``values`` are quantities
with units, read exactly and bounded (see :func:`robodyn.solvers.expressions.units.parse_quantity`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.body_checks import check_at_values, check_total_mass
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.exercise.load_parts import read_parts
from robodyn.solvers.exercise.load_shape import SHAPE_KEYS, read_shape
from robodyn.solvers.exercise.load_units import read_units
from robodyn.solvers.exercise.orientation import ORIENTATION_KEYS, read_orientation
from robodyn.solvers.expressions.units import parse_quantity

if TYPE_CHECKING:
    from robodyn.solvers.exercise.loader import SymbolRoles

__all__ = ["body_problem"]

def body_problem(r: FieldReader, roles: SymbolRoles, want: tuple[str, ...]) -> m.BodyProblem:
    """The :class:`BodyProblem` of the file read by ``r``; ``want`` is already read."""
    if not r.has(("body",)):
        raise r.error((), "missing key 'body'", hint="describe the body: shape, dimensions, mass")
    body = _body(r, roles)
    frames = _frames(r) if r.has(("frames",)) else ()
    units = read_units(r)
    values = _body_values(r, body) if r.has(("values",)) else {}
    _check_values(r, body, {symbol: quantity.si for symbol, quantity in values.items()})
    return m.BodyProblem(body=body, frames=frames, want=want, values=values,
                         units=units)


def _body(r: FieldReader, roles: SymbolRoles) -> m.Body:
    p = ("body",)
    if not isinstance(r.get(p), dict) or r.get(p).get("shape") != "composite":
        r.mapping(p, SHAPE_KEYS, required=("shape",))
        return read_shape(r, p, roles, r.string(p + ("shape",), m.SHAPES))
    r.mapping(p, ("shape", "parts"), required=("shape", "parts"))
    return m.Body(shape="composite", parts=read_parts(r, p + ("parts",), roles))


def _check_values(r: FieldReader, body: m.Body, subs: dict) -> None:
    """Signs at the values; a composite's total mass stays positive."""
    from robodyn.solvers.bodies.integrals import integrate_over, region_of   # (bodies imports this package)
    if body.shape != "composite":
        if subs:
            check_at_values(r, ("body",), body, subs)
        return
    total = sp.Integer(0)
    for index, part in enumerate(body.parts):
        if subs:
            check_at_values(r, ("body", "parts", index), part.body, subs)
        mass = part.body.mass
        if mass is None:
            mass = integrate_over(region_of(part.body), part.body.density)
        total += -mass if part.remove else mass
    if any(part.remove for part in body.parts):
        check_total_mass(r, ("body", "parts"), total, subs)


def _frames(r: FieldReader) -> tuple[m.Frame, ...]:
    p = ("frames",)
    if not isinstance(r.get(p), dict):
        raise r.error(p, "expected a mapping frame name: frame", hint='e.g. frames: {"1": {origin: [0, 0, 0]}}')
    frames = []
    for key in r.get(p):
        fp = p + (key,)
        r.mapping(fp, ("origin", "p_com") + ORIENTATION_KEYS)
        has_origin, has_p = r.has(fp + ("origin",)), r.has(fp + ("p_com",))
        if has_origin == has_p:
            raise r.error(fp, "give either 'origin' or 'p_com'",
                          hint="origin: the frame's origin in shape coordinates; p_com: the centre of mass seen from the frame")
        orientation = read_orientation(r, fp, r_is_attitude=False)
        origin = r.vector(fp + ("origin",)) if has_origin else None
        p_com = r.vector(fp + ("p_com",)) if has_p else None
        frames.append(m.Frame(name=str(key), R=sp.ImmutableMatrix(orientation.attitude.T),
                              origin=origin, p_com=p_com, reading=orientation.reading))
    return tuple(frames)


def _body_values(r: FieldReader, body: m.Body) -> dict[sp.Symbol, m.Quantity]:
    p = ("values",)
    values = r.get(p)
    if not isinstance(values, dict):
        raise r.error(p, "expected a mapping symbol: value", hint="e.g. values: {R: 100 mm}")
    known = _body_symbols(body)
    result = {}
    for name in values:
        vp = p + (name,)
        symbol = known.get(str(name))
        if symbol is None:
            raise r.error(vp, f"no symbol '{name}' in this body",
                          hint=f"symbols: {', '.join(sorted(known)) or 'none'}")
        raw = values[name]
        if isinstance(raw, bool) or not isinstance(raw, (int, float, str)):
            raise r.error(vp, "expected a number, optionally with a unit (e.g. 100 mm)")
        try:
            value, unit, si = parse_quantity(repr(raw) if isinstance(raw, float) else str(raw))
        except ExpressionError as error:
            raise r.error(vp, str(error), hint="write e.g. 100 mm or 2700 kg/m^3") from None
        if symbol.is_positive and not si > 0:
            raise r.error(vp, f"{name} = {raw} is not positive, but {name} is a size, mass or "
                              "density of the body", hint="give a number greater than 0")
        result[symbol] = m.Quantity(value=value, unit=unit, si=si)
    return result


def _body_symbols(body: m.Body) -> dict[str, sp.Symbol]:
    """The names of the body's quantities (its parts' too, with their poses)."""
    exprs = [body.mass, body.density, *body.dimensions.values()]
    if body.region:
        for _, low, high in body.region.bounds:
            exprs += [low, high]
    coordinates = {b[0] for b in body.region.bounds} if body.region else set()
    names = {}
    for expr in exprs:
        if isinstance(expr, sp.Basic):
            names.update({s.name: s for s in expr.free_symbols if s not in coordinates})
    for part in body.parts:
        names.update(_body_symbols(part.body))
        for expr in (part.position, part.attitude):
            names.update({s.name: s for s in expr.free_symbols})
    return names
