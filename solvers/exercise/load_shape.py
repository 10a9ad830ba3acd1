"""Reading one shape at a key path: a primitive with ``dimensions``, a ``custom`` region or a
``point`` mass, with its ``mass`` and/or ``density`` (the ``body`` of a body exercise, or a
part of a composite one).

Sizes are marked positive in the symbol roles; numbers that must be positive are checked
here (:mod:`body_checks`), so ``radius: -0.1``, a tube whose inner radius is not below the
outer one, a region with an empty range and ``mass: 0`` are located errors.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import sympy as sp

from robodyn.solvers.exercise import body_checks as checks
from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader

if TYPE_CHECKING:
    from robodyn.solvers.exercise.loader import SymbolRoles

__all__ = ["SHAPE_DIMENSIONS", "COORDINATE_NAMES", "SHAPE_KEYS", "read_shape"]

SHAPE_DIMENSIONS = {
    "cuboid": ("x", "y", "z"),
    "cylinder": ("radius", "height"),
    "tube": ("inner_radius", "outer_radius", "height"),
    "cone": ("radius", "height"),
    "sphere": ("radius",),
    "rod": ("length",),
}
COORDINATE_NAMES = {"cartesian": ("x", "y", "z"), "cylindrical": ("r", "phi", "z"),
                    "spherical": ("r", "theta", "phi")}
SHAPE_KEYS = ("shape", "dimensions", "mass", "density", "region")


def read_shape(r: FieldReader, p: tuple, roles: SymbolRoles, shape: str) -> m.Body:
    """The body at ``p`` whose ``shape`` (not composite) is already read."""
    mass = r.expression(p + ("mass",)) if r.has(p + ("mass",)) else None
    density = r.expression(p + ("density",)) if r.has(p + ("density",)) else None
    if mass is None and density is None:
        raise r.error(p, "give the mass, the density or both", hint="add 'mass: m' or 'density: rho'")
    region = None
    dimensions: dict[str, sp.Expr] = {}
    if shape == "point":
        for key in ("dimensions", "region", "density"):
            if r.has(p + (key,)):
                raise r.error(p + (key,), f"a point mass has no {key}", hint="give only its mass: 'mass: m'")
        if mass is None:
            raise r.error(p, "a point needs its mass", hint="add 'mass: m'")
    elif shape == "custom":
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
        names = SHAPE_DIMENSIONS[shape]
        if not r.has(p + ("dimensions",)):
            raise r.error(p, "missing key 'dimensions'", hint=f"a {shape} needs {', '.join(names)}")
        r.mapping(p + ("dimensions",), names, required=names)
        dimensions = {n: r.expression(p + ("dimensions", n)) for n in names}
    roles.mark_positive(mass, *dimensions.values())
    if density is not None and region is None:
        roles.mark_positive(density)
    body = m.Body(shape=shape, dimensions=dimensions, mass=mass, density=density, region=region)
    checks.check_shape(r, p, body)
    return body


def _region(r: FieldReader, p: tuple) -> m.Region:
    r.mapping(p, ("coordinates", "bounds"), required=("coordinates", "bounds"))
    system = r.string(p + ("coordinates",), tuple(COORDINATE_NAMES))
    names = COORDINATE_NAMES[system]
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
