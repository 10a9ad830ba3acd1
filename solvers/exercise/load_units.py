"""Reading of an exercise's ``units:``, the units its numeric results are given in.

Bodies take ``length``, ``mass`` and ``inertia``; robots also ``force``, ``torque`` and
``angle``. Each value is a unit string (``mm``, ``g``, ``g*cm^2``, ``N*mm``, ``deg``) whose
dimension must be the kind's. What is not given follows from the rest
(:func:`robodyn.solvers.expressions.units.unit_of`): inertia is mass·length², force N,
torque N·m, angle rad.

>>> from robodyn.solvers.exercise.yaml_source import read_yaml_text
>>> from robodyn.solvers.exercise.field_reader import FieldReader
>>> data, lines = read_yaml_text("units: {length: mm, torque: N*mm}")
>>> read_units(FieldReader(data, lines, "e.yaml", None), ROBOT_UNIT_KINDS)
{'length': 'mm', 'torque': 'N*mm'}
"""

from __future__ import annotations

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.expressions.units import KINDS, unit_dimension

__all__ = ["read_units", "BODY_UNIT_KINDS", "ROBOT_UNIT_KINDS"]

BODY_UNIT_KINDS = ("length", "mass", "inertia")
ROBOT_UNIT_KINDS = ("length", "mass", "inertia", "force", "torque", "angle")
_EXAMPLES = {"length": "mm", "mass": "g", "inertia": "g*cm^2", "force": "N", "torque": "N*m",
             "angle": "deg"}


def read_units(r: FieldReader, kinds: tuple[str, ...] = BODY_UNIT_KINDS) -> dict[str, str]:
    """``{kind: unit}`` of the file's ``units:`` ({} without it); each unit of its kind."""
    p = ("units",)
    if not r.has(p):
        return {}
    result = {}
    for kind in r.mapping(p, kinds):
        text = r.string(p + (kind,))
        hint = f"e.g. {kind}: {_EXAMPLES[kind]}"
        try:
            _, dimension = unit_dimension(text)
        except ExpressionError as error:
            raise r.error(p + (kind,), str(error), hint=hint) from None
        if dimension != KINDS[kind]:
            raise r.error(p + (kind,), f"'{text}' is not a unit of {kind}", hint=hint)
        result[kind] = text
    return result
