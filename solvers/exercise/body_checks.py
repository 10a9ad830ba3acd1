"""Honest validation of a body: sizes, masses and densities are positive, a tube's inner radius
is below its outer one, a custom region is not empty, a composite keeps a positive mass.

Each failure is a located :class:`ExerciseError` (file, line, key). A number is checked as
written; a symbol is positive by assumption (the loader's symbol roles), so a formula is
refused when its sign is known to be wrong (``-R``) and checked again at the exercise's
``values`` (:func:`check_at_values`). A region's ranges are checked at the values, or at a few
sample points when symbols are left (refused only when empty at every one of them).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

import sympy as sp

from robodyn.solvers.exercise import model as m
from robodyn.solvers.expressions.numbers import as_sympy

if TYPE_CHECKING:
    from robodyn.solvers.exercise.field_reader import FieldReader

__all__ = ["check_shape", "check_at_values", "check_total_mass"]

_WHAT = {"x": "a length", "y": "a length", "z": "a length", "radius": "a radius",
         "inner_radius": "a radius", "outer_radius": "a radius", "height": "a height",
         "length": "a length"}
#: parameter values of the sample points, one list per sample (a parameter takes the entry
#: of its index in the sorted names, modulo the length)
_SAMPLES = ((1.3, 2.9, 0.7, 1.9, 3.7), (2.3, 0.6, 1.7, 4.1, 1.1), (0.9, 1.6, 3.1, 0.8, 2.6))


def _sign_error(r: FieldReader, path: tuple, what: str, expr: sp.Expr, value: sp.Expr | None):
    written = sp.sstr(expr)
    if value is None:
        return r.error(path, f"{what} must be positive, got {written}",
                       hint="give a number greater than 0" if not expr.free_symbols
                       else "a size, mass or density is positive: check the signs")
    return r.error(path, f"{what} must be positive, but {written} is {sp.sstr(sp.N(value, 6))} "
                         "with the values given", hint="check the values or the formula")


def _positive(r: FieldReader, path: tuple, what: str, expr: sp.Expr | None,
              subs: Mapping | None = None) -> None:
    if expr is None or (subs and expr in subs):
        return   # a size given by a value is checked where the value is read (values.<name>)
    value = as_sympy(expr).subs(subs) if subs else expr
    if value.free_symbols:
        if subs is None and value.is_positive is False:
            raise _sign_error(r, path, what, expr, None)
        return
    if not (value.is_positive or (value.is_positive is None and float(value) > 0)):
        raise _sign_error(r, path, what, expr, value if subs else None)


def _checks(body: m.Body) -> list[tuple[tuple, str, sp.Expr]]:
    """(relative key path, what, expression) of every quantity of ``body`` that is positive."""
    found = [(("mass",), "the mass", body.mass)]
    if body.region is None:
        found.append((("density",), "the density", body.density))
    found += [(("dimensions", name), f"{_WHAT[name]} ({name})", value)
              for name, value in body.dimensions.items()]
    if body.shape == "tube":
        d = body.dimensions
        found.append((("dimensions", "inner_radius"),
                      "the wall (outer_radius - inner_radius) of the tube",
                      d["outer_radius"] - d["inner_radius"]))
    return [entry for entry in found if entry[2] is not None]


def check_shape(r: FieldReader, p: tuple, body: m.Body) -> None:
    """Signs as written (no values); a region's ranges at sample points."""
    for key, what, expr in _checks(body):
        _positive(r, p + key, what, expr)
    if body.region is not None:
        _check_region(r, p + ("region",), body.region, {})


def check_at_values(r: FieldReader, p: tuple, body: m.Body, subs: Mapping) -> None:
    """The same checks with the exercise's values (SI) substituted."""
    for key, what, expr in _checks(body):
        _positive(r, p + key, what, expr, subs)
    if body.region is not None:
        _check_region(r, p + ("region",), body.region, subs)
    if body.region is not None and body.density is not None:
        coordinates = {bound[0] for bound in body.region.bounds}
        if not (body.density.free_symbols & coordinates):
            _positive(r, p + ("density",), "the density", body.density, subs)


def _check_region(r: FieldReader, p: tuple, region: m.Region, subs: Mapping) -> None:
    """Each range [lower, upper] must be non-empty: refused when it is empty at every sample."""
    coordinates = [bound[0] for bound in region.bounds]
    parameters = sorted({s for _, low, high in region.bounds for s in (low.free_symbols | high.free_symbols)}
                        - set(coordinates) - set(subs), key=lambda s: s.name)
    for coordinate, low, high in region.bounds:
        width = high - low
        if not width.free_symbols and not (width.is_positive or width.is_positive is None and float(width) > 0):
            raise r.error(p + ("bounds", coordinate.name),
                          f"the range of {coordinate.name} is empty ({sp.sstr(low)} to {sp.sstr(high)})",
                          hint="write [lower, upper] with lower < upper")
    if not any(low.free_symbols | high.free_symbols for _, low, high in region.bounds):
        return
    empty_at: dict[str, int] = {}
    for sample in _SAMPLES:
        point = dict(subs)
        point.update({s: sample[i % len(sample)] for i, s in enumerate(parameters)})
        for coordinate, low, high in reversed(region.bounds):   # outermost first
            lo, hi = (float(sp.N(b.subs(point))) for b in (low, high))
            if not hi > lo:
                empty_at[coordinate.name] = empty_at.get(coordinate.name, 0) + 1
                break
            point[coordinate] = (lo + hi) / 2
    for name, count in empty_at.items():
        if count == len(_SAMPLES) or (subs and not parameters):
            bound = next(b for b in region.bounds if b[0].name == name)
            where = "with the values given" if subs else "for any sizes tried"
            raise r.error(p + ("bounds", name),
                          f"the range of {name} ({sp.sstr(bound[1])} to {sp.sstr(bound[2])}) is empty {where}: "
                          "the region has no volume", hint="write [lower, upper] with lower < upper")


def check_total_mass(r: FieldReader, p: tuple, total: sp.Expr, subs: Mapping) -> None:
    """A composite with removed parts must keep a positive mass."""
    value = total.subs(subs) if subs else total
    if value.free_symbols:
        if value.is_positive is False:
            raise r.error(p, f"the composite's mass {sp.sstr(total)} is not positive",
                          hint="a removed part cannot weigh more than the parts it is cut from")
        return
    if not float(value) > 0:
        raise r.error(p, f"the composite's mass {sp.sstr(total)} is {sp.sstr(sp.N(value, 6))}, not positive",
                      hint="a removed part cannot weigh more than the parts it is cut from")
