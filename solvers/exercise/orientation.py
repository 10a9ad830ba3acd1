"""An attitude read at a key path: ``R`` (a matrix) | ``rpy`` | ``euler_zyx`` | ``euler_zyz`` |
``axis_angle``, exactly one of them (none: the identity).

Angles are radians unless written with ``deg`` (``90 deg``, ``30deg``: exactly pi/6, so the
entries are exact: cos 30° is sqrt(3)/2). Every form gives the *attitude* A of a part or a
frame in the body's frame, URDF's reading: its columns are the part's (frame's) axes written
in body coordinates, so a part's points are x_body = position + A x_part.

- ``rpy: [r, p, y]``: roll, pitch, yaw about the fixed x, y, z axes: A = R_z(y) R_y(p) R_x(r);
- ``euler_zyx: [a, b, c]``: about z, then the new y, then the new x: A = R_z(a) R_y(b) R_x(c)
  (the same matrix as ``rpy: [c, b, a]``);
- ``euler_zyz: [a, b, c]``: A = R_z(a) R_y(b) R_z(c);
- ``axis_angle: {axis: [kx, ky, kz], angle: t}``: Rodrigues,
  A = cos t 1 + sin t [k]x + (1 - cos t) k k^T with k the unit axis;
- ``R``: a matrix, which means A for a part and A^T (R_C^F) for a frame (``r_is_attitude``).

A numeric ``R`` must be a rotation. Decimals are accepted when the matrix is a rotation to
1e-6, or when rounding each entry to the exact value it obviously stands for (0.866 is
sqrt(3)/2, 0.7071 is sqrt(2)/2) makes it an exact one; ``Orientation.reading`` says which
(``rounded`` or ``floats``) so the solution can say so.

>>> import sympy as sp
>>> rpy_matrix(0, 0, sp.pi / 2)
Matrix([
[0, -1, 0],
[1,  0, 0],
[0,  0, 1]])
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Literal

import sympy as sp

if TYPE_CHECKING:
    from robodyn.solvers.exercise.field_reader import FieldReader

__all__ = ["ORIENTATION_KEYS", "Orientation", "read_orientation", "rot_x", "rot_y", "rot_z",
           "rpy_matrix", "axis_angle_matrix"]

ORIENTATION_KEYS = ("R", "rpy", "euler_zyx", "euler_zyz", "axis_angle")
#: how far a matrix of decimals may be from a rotation (R R^T - 1 and det R - 1, entrywise)
TOLERANCE = 1e-6
#: how close a decimal must be to an exact value to stand for it (0.866 for sqrt(3)/2)
_ROUNDING = 5e-4


@lru_cache(maxsize=None)
def _exact_values() -> tuple[sp.Expr, ...]:
    """The exact values a decimal may stand for, built when a decimal is first read (not at
    import: every command that loads an exercise would pay for them). Written out, not
    through nsimplify, which would turn cos 15° into sqrt(1/2 + sqrt(3)/4)."""
    return (sp.S.Zero, sp.S.One, sp.Rational(1, 2), sp.sqrt(2) / 2, sp.sqrt(3) / 2,
            sp.sqrt(3) / 3, sp.sqrt(6) / 3, sp.Rational(1, 3), sp.Rational(2, 3),
            (sp.sqrt(6) - sp.sqrt(2)) / 4, (sp.sqrt(6) + sp.sqrt(2)) / 4)


_HINT = ("a rotation has orthonormal rows and det R = +1; or give the attitude by angles, "
         "e.g. rpy: [0, 0, 90 deg] or axis_angle: {axis: [0, 0, 1], angle: 90 deg}")


@dataclass(frozen=True)
class Orientation:
    """The attitude A (columns: the axes in body coordinates) and how it was written."""

    attitude: sp.ImmutableMatrix
    key: str | None = None                                  # the key that gave it; None: identity
    reading: Literal["exact", "rounded", "floats"] = "exact"  # how a numeric R was read
    written: sp.ImmutableMatrix | None = None               # R as written, when not exact


def rot_x(angle: sp.Expr) -> sp.ImmutableMatrix:
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.ImmutableMatrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(angle: sp.Expr) -> sp.ImmutableMatrix:
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.ImmutableMatrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(angle: sp.Expr) -> sp.ImmutableMatrix:
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.ImmutableMatrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rpy_matrix(roll: sp.Expr, pitch: sp.Expr, yaw: sp.Expr) -> sp.ImmutableMatrix:
    """A = R_z(yaw) R_y(pitch) R_x(roll) (URDF)."""
    return sp.ImmutableMatrix(rot_z(yaw) * rot_y(pitch) * rot_x(roll))


def axis_angle_matrix(axis: sp.ImmutableMatrix, angle: sp.Expr) -> sp.ImmutableMatrix:
    """Rodrigues' formula for the unit vector along ``axis`` (any non-zero length)."""
    k = axis / sp.sqrt(sum(entry ** 2 for entry in axis))
    k = k.applyfunc(sp.radsimp)
    skew = sp.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    c, s = sp.cos(angle), sp.sin(angle)
    return sp.ImmutableMatrix((c * sp.eye(3) + s * skew + (1 - c) * k * k.T).applyfunc(sp.simplify))


def read_orientation(r: FieldReader, path: tuple, *, r_is_attitude: bool) -> Orientation:
    """The attitude given at ``path`` (a mapping that may hold one of ORIENTATION_KEYS)."""
    given = [key for key in ORIENTATION_KEYS if r.has(path + (key,))]
    if len(given) > 1:
        raise r.error(path + (given[1],), f"give one orientation, not both '{given[0]}' and '{given[1]}'",
                      hint="keep exactly one of " + ", ".join(ORIENTATION_KEYS))
    if not given:
        return Orientation(sp.ImmutableMatrix(sp.eye(3)))
    key = given[0]
    kp = path + (key,)
    if key == "R":
        orientation = _matrix(r, kp)
        if r_is_attitude:
            return orientation
        return Orientation(orientation.attitude.T, key, orientation.reading, orientation.written)
    if key == "axis_angle":
        r.mapping(kp, ("axis", "angle"), required=("axis", "angle"))
        axis = r.vector(kp + ("axis",))
        if not axis.free_symbols and all(entry == 0 for entry in axis):
            raise r.error(kp + ("axis",), "the axis is the zero vector", hint="e.g. axis: [0, 0, 1]")
        return Orientation(axis_angle_matrix(axis, r.angle(kp + ("angle",))), key)
    r.sequence(kp, 3)
    a, b, c = (r.angle(kp + (i,)) for i in range(3))
    if key == "rpy":
        attitude = rpy_matrix(a, b, c)
    elif key == "euler_zyx":
        attitude = sp.ImmutableMatrix(rot_z(a) * rot_y(b) * rot_x(c))
    else:
        attitude = sp.ImmutableMatrix(rot_z(a) * rot_y(b) * rot_z(c))
    return Orientation(attitude, key)


def _matrix(r: FieldReader, path: tuple) -> Orientation:
    """A matrix that must be a rotation when it is numeric (exact, rounded or to 1e-6)."""
    R = r.matrix(path)
    if R.free_symbols or _is_rotation(R):
        return Orientation(R, "R")
    rounded = R.applyfunc(_round)
    if _is_rotation(rounded):
        return Orientation(rounded, "R", "rounded", R)
    values = [[float(R[i, j]) for j in range(3)] for i in range(3)]
    floats = sp.Matrix(values)
    deviation = max(abs(v) for v in (floats * floats.T - sp.eye(3)))
    if deviation > TOLERANCE:
        raise r.error(path, "is not a rotation matrix: its rows are not orthonormal "
                            f"(R R^T differs from the identity by up to {float(deviation):.3g})",
                      hint=_HINT)
    det = floats.det()
    if det < 0:
        raise r.error(path, "is a reflection, not a rotation (det R = -1)", hint=_HINT)
    return Orientation(sp.ImmutableMatrix(3, 3, [sp.Float(v, 15) for row in values for v in row]),
                       "R", "floats", R)


def _is_rotation(R: sp.MatrixBase) -> bool:
    return (sp.simplify(R * R.T - sp.eye(3)) == sp.zeros(3)
            and sp.simplify(R.det() - 1) == 0)


def _round(entry: sp.Expr) -> sp.Expr:
    """The exact value a decimal obviously stands for (0.866 -> sqrt(3)/2), else itself."""
    value = float(entry)
    for exact in _exact_values():
        for signed in (exact, -exact):
            if abs(value - float(signed)) <= _ROUNDING:
                return signed
    return entry
