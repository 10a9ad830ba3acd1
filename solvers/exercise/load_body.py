"""Loading of a body exercise: the body (shape, dimensions or region), frames, units, values.

Called by :func:`robodyn.solvers.exercise.loader.load_exercise` once the top-level keys are
read. Sizes (masses, densities, dimensions, the region's bounds) are marked positive in the
symbol roles; a frame's ``R`` must be a rotation; ``values`` are quantities with units, read
exactly and bounded (see :func:`robodyn.solvers.expressions.units.parse_quantity`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.exercise.load_units import read_units
from robodyn.solvers.expressions.units import parse_quantity

if TYPE_CHECKING:
    from robodyn.solvers.exercise.loader import SymbolRoles

__all__ = ["body_problem"]

_SHAPE_DIMENSIONS = {
    "cuboid": ("x", "y", "z"),
    "cylinder": ("radius", "height"),
    "tube": ("inner_radius", "outer_radius", "height"),
    "cone": ("radius", "height"),
    "sphere": ("radius",),
    "rod": ("length",),
}
_COORDINATES = {"cartesian": ("x", "y", "z"), "cylindrical": ("r", "phi", "z"),
                "spherical": ("r", "theta", "phi")}


def body_problem(r: FieldReader, roles: SymbolRoles, want: tuple[str, ...]) -> m.BodyProblem:
    """The :class:`BodyProblem` of the file read by ``r``; ``want`` is already read."""
    if not r.has(("body",)):
        raise r.error((), "missing key 'body'", hint="describe the body: shape, dimensions, mass")
    body = _body(r, roles)
    frames = _frames(r) if r.has(("frames",)) else ()
    units = read_units(r)
    values = _body_values(r, body) if r.has(("values",)) else {}
    return m.BodyProblem(body=body, frames=frames, want=want, values=values,
                         units=units)


def _body(r: FieldReader, roles: SymbolRoles) -> m.Body:
    p = ("body",)
    r.mapping(p, ("shape", "dimensions", "mass", "density", "region"), required=("shape",))
    shape = r.string(p + ("shape",), m.SHAPES)
    mass = r.expression(p + ("mass",)) if r.has(p + ("mass",)) else None
    density = r.expression(p + ("density",)) if r.has(p + ("density",)) else None
    if mass is None and density is None:
        raise r.error(p, "give the mass, the density or both", hint="add 'mass: m' or 'density: rho'")
    region = None
    dimensions: dict[str, sp.Expr] = {}
    if shape == "custom":
        if r.has(p + ("dimensions",)):
            raise r.error(p + ("dimensions",), "a custom body has a region, not dimensions")
        if not r.has(p + ("region",)):
            raise r.error(p, "missing key 'region'", hint="give coordinates and bounds of the region")
        if density is None:
            raise r.error(p, "a custom body needs its density", hint="add 'density: rho'")
        region = _region(r, p + ("region",))
        coordinates = {bound[0] for bound in region.bounds}
        for _, low, high in region.bounds:  # sizes of the region are lengths (or angles): positive
            roles.mark_positive(*(s for s in (low.free_symbols | high.free_symbols) - coordinates))
    else:
        if r.has(p + ("region",)):
            raise r.error(p + ("region",), f"a {shape} is given by dimensions, not a region",
                          hint="use shape: custom for a region")
        names = _SHAPE_DIMENSIONS[shape]
        if not r.has(p + ("dimensions",)):
            raise r.error(p, "missing key 'dimensions'", hint=f"a {shape} needs {', '.join(names)}")
        r.mapping(p + ("dimensions",), names, required=names)
        dimensions = {n: r.expression(p + ("dimensions", n)) for n in names}
    roles.mark_positive(mass, *dimensions.values())
    if density is not None and region is None:
        roles.mark_positive(density)
    return m.Body(shape=shape, dimensions=dimensions, mass=mass, density=density, region=region)


def _region(r: FieldReader, p: tuple) -> m.Region:
    r.mapping(p, ("coordinates", "bounds"), required=("coordinates", "bounds"))
    system = r.string(p + ("coordinates",), tuple(_COORDINATES))
    names = _COORDINATES[system]
    bounds_map = r.mapping(p + ("bounds",), names, required=names)
    bounds = []
    for name in bounds_map:  # file order is innermost first
        bp = p + ("bounds", name)
        r.sequence(bp, 2)
        bounds.append((r.symbol(name), r.expression(bp + (0,)), r.expression(bp + (1,))))
    # a bound may only use the coordinates integrated after it (outer ones)
    for position, (coordinate, low, high) in enumerate(bounds):
        inner = {b[0] for b in bounds[: position + 1]}
        used = (low.free_symbols | high.free_symbols) & inner
        if used:
            bad = ", ".join(sorted(s.name for s in used))
            raise r.error(p + ("bounds", coordinate.name),
                          f"the bounds of {coordinate.name} use {bad}, which is integrated before or with it",
                          hint="list the innermost integral first; a bound may use only coordinates listed after it")
    return m.Region(coordinates=system, bounds=tuple(bounds))


def _frames(r: FieldReader) -> tuple[m.Frame, ...]:
    p = ("frames",)
    if not isinstance(r.get(p), dict):
        raise r.error(p, "expected a mapping frame name: frame", hint='e.g. frames: {"1": {origin: [0, 0, 0]}}')
    frames = []
    for key in r.get(p):
        fp = p + (key,)
        r.mapping(fp, ("origin", "R", "p_com"))
        has_origin, has_p = r.has(fp + ("origin",)), r.has(fp + ("p_com",))
        if has_origin == has_p:
            raise r.error(fp, "give either 'origin' or 'p_com'",
                          hint="origin: the frame's origin in shape coordinates; p_com: the centre of mass seen from the frame")
        R = r.matrix(fp + ("R",)) if r.has(fp + ("R",)) else sp.ImmutableMatrix(sp.eye(3))
        _check_rotation(r, fp + ("R",), R)
        origin = r.vector(fp + ("origin",)) if has_origin else None
        p_com = r.vector(fp + ("p_com",)) if has_p else None
        frames.append(m.Frame(name=str(key), R=R, origin=origin, p_com=p_com))
    return tuple(frames)


def _check_rotation(r: FieldReader, path: tuple, R: sp.ImmutableMatrix) -> None:
    if R.free_symbols:
        return
    if sp.simplify(R * R.T - sp.eye(3)) != sp.zeros(3) or sp.simplify(R.det() - 1) != 0:
        raise r.error(path, "is not a rotation matrix (R R^T = 1 and det R = +1)",
                      hint="each row and column is a unit vector; swap a sign to make det R = +1")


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
    exprs = [body.mass, body.density, *body.dimensions.values()]
    if body.region:
        for _, low, high in body.region.bounds:
            exprs += [low, high]
    coordinates = {b[0] for b in body.region.bounds} if body.region else set()
    names = {}
    for expr in exprs:
        if isinstance(expr, sp.Basic):
            names.update({s.name: s for s in expr.free_symbols if s not in coordinates})
    return names
