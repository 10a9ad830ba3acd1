"""Reading the ``parts`` of a composite body (``shape: composite``).

Each part is a shape of its own (any primitive, a custom region or a point mass, read by
:func:`load_shape.read_shape`) with a ``name``, a ``position`` (where the part's own origin
sits in the body's frame), an attitude (one of the keys of :mod:`orientation`; a part's
``R`` is its attitude A) and ``remove: true`` for a hole or a pocket.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

import sympy as sp

from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.exercise.load_shape import SHAPE_KEYS, read_shape
from robodyn.solvers.exercise.orientation import ORIENTATION_KEYS, read_orientation

if TYPE_CHECKING:
    from robodyn.solvers.exercise.loader import SymbolRoles

__all__ = ["PART_KEYS", "read_parts"]

PART_KEYS = ("name",) + SHAPE_KEYS + ("position",) + ORIENTATION_KEYS + ("remove",)
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]{0,23}")


def read_parts(r: FieldReader, p: tuple, roles: SymbolRoles) -> tuple[m.Part, ...]:
    """The parts listed at ``p`` (``body.parts``), in the file's order."""
    if not r.has(p):
        raise r.error(p[:-1], "missing key 'parts'", hint="a composite lists its parts: parts: [{shape: ...}, ...]")
    items = r.sequence(p)
    if not items:
        raise r.error(p, "a composite needs at least one part", hint="list its parts, e.g. - {shape: cuboid, ...}")
    parts: list[m.Part] = []
    for index in range(len(items)):
        parts.append(_part(r, p + (index,), index, roles))
    names = [part.name for part in parts]
    for index, name in enumerate(names):
        if name in names[:index]:
            raise r.error(p + (index, "name"), f"the name '{name}' is used by another part",
                          hint="give every part its own name")
    return tuple(parts)


def _part(r: FieldReader, pp: tuple, index: int, roles: SymbolRoles) -> m.Part:
    r.mapping(pp, PART_KEYS, required=("shape",))
    shape = r.string(pp + ("shape",))
    if shape == "composite":
        raise r.error(pp + ("shape",), "a part cannot itself be a composite",
                      hint="list its pieces as parts of this body")
    shape = r.string(pp + ("shape",), m.PART_SHAPES)
    name = str(index + 1)
    if r.has(pp + ("name",)):
        name = r.string(pp + ("name",))
        if not _NAME.fullmatch(name):
            raise r.error(pp + ("name",), f"'{name}' is not a plain name",
                          hint="a letter, then letters or digits (at most 24), e.g. plate, bore2")
    remove = False
    if r.has(pp + ("remove",)):
        remove = r.get(pp + ("remove",))
        if not isinstance(remove, bool):
            raise r.error(pp + ("remove",), "expected true or false", hint="remove: true subtracts the part")
    if remove and shape == "point":
        raise r.error(pp + ("remove",), "a point mass cannot be removed",
                      hint="remove a shape with a density (a hole, a pocket)")
    position = r.vector(pp + ("position",)) if r.has(pp + ("position",)) else sp.ImmutableMatrix([0, 0, 0])
    orientation = read_orientation(r, pp, r_is_attitude=True)
    body = read_shape(r, pp, roles, shape)
    return m.Part(name=name, body=body, position=position, attitude=orientation.attitude,
                  remove=remove, reading=orientation.reading)
