"""A robot link's physical data, read and checked: mass, inertia, friction, motor.

Called by :mod:`robodyn.solvers.exercise.load_robot` for each row of the DH table. What a
number can be checked for, it is: a link's mass is positive; an inertia given as numbers is
physical -- positive semi-definite, and its principal moments obey the triangle inequality
I1 + I2 ≥ I3 (for every permutation). Both hold exactly when the tensor I and the second
moments Σ = ½ tr(I) 1 − I are positive semi-definite (Σ = ∫ r rᵀ dm, whose eigenvalues are
(I_j + I_k − I_i)/2), which is decided exactly by their principal minors. A point mass says
so with ``inertia: 0``; three zeros are refused, as they usually mean a forgotten tensor.
Symbols are positive by assumption (the loader marks them), so they pass.
"""

from __future__ import annotations

from itertools import combinations

import sympy as sp

from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader

__all__ = ["link_mass", "link_inertia", "link_friction", "link_motor", "is_physical_inertia"]

_SHAPES_HINT = ("give 3 values [Ixx, Iyy, Izz], 6 values [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], "
                "a 3x3 matrix, or 0 for a point mass")


def link_mass(r: FieldReader, p: tuple) -> sp.Expr:
    """The mass at ``p``: a positive number, or a formula that is not provably ≤ 0."""
    mass = r.expression(p)
    if mass.is_positive is False:
        raise r.error(p, f"a link's mass must be positive, got {sp.sstr(mass)}",
                      hint="give the mass in kg (> 0) or a name such as m1; a mass that is "
                           "neglected is a name given the value 0 in values")
    return mass


def link_inertia(r: FieldReader, p: tuple) -> sp.ImmutableMatrix:
    """The tensor about the centre of mass at ``p``, checked when it is numeric."""
    value = r.get(p)
    if isinstance(value, (int, float)) and not isinstance(value, bool) and value == 0:
        return sp.ImmutableMatrix(sp.zeros(3))   # a point mass, said explicitly
    if isinstance(value, list) and value and all(isinstance(v, list) for v in value):
        tensor = r.matrix(p)
        if tensor != tensor.T:
            raise r.error(p, "an inertia tensor must be symmetric", hint=_SHAPES_HINT)
        return _checked(r, p, tensor, principal=False)
    if not isinstance(value, list) or len(value) not in (3, 6):
        raise r.error(p, "wrong shape for an inertia", hint=_SHAPES_HINT)
    entries = [r.expression(p + (i,)) for i in range(len(value))]
    if len(entries) == 3:
        return _checked(r, p, sp.ImmutableMatrix(sp.diag(*entries)), principal=True)
    xx, yy, zz, xy, xz, yz = entries
    return _checked(r, p, sp.ImmutableMatrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]),
                    principal=False)


def _checked(r: FieldReader, p: tuple, tensor: sp.ImmutableMatrix, principal: bool) -> sp.ImmutableMatrix:
    if all(e == 0 for e in tensor):
        raise r.error(p, "an inertia of zeros: for a point mass write 'inertia: 0'",
                      hint="a link with a size has positive principal moments; "
                           "write inertia: 0 when the link is a point mass")
    for k in range(3):
        moment = tensor[k, k]
        if moment.is_negative:
            raise r.error(p, f"a moment of inertia must not be negative, got {sp.sstr(moment)}",
                          hint="moments of inertia (the diagonal) are ≥ 0")
    if tensor.free_symbols:
        return tensor
    if not is_physical_inertia(tensor):
        what = "principal moments" if principal else "tensor"
        raise r.error(p, f"this inertia {what} is not physical: it must be positive "
                         "semi-definite and its principal moments must obey the triangle "
                         "inequality (I1 + I2 ≥ I3 for each one)",
                      hint="check the values: no moment exceeds the sum of the other two")
    return tensor


def _semidefinite(A: sp.Matrix) -> bool:
    """All principal minors ≥ 0 (exact for rational entries, with a small float tolerance)."""
    n = A.rows
    scale = max((abs(e) for e in A), default=sp.S.One) or sp.S.One
    for size in range(1, n + 1):
        for rows in combinations(range(n), size):
            minor = A.extract(list(rows), list(rows)).det()
            if minor < -sp.Float(1e-12) * scale ** size:
                return False
    return True


def is_physical_inertia(tensor: sp.MatrixBase) -> bool:
    """Whether a numeric tensor about the centre of mass can belong to a body.

    >>> is_physical_inertia(sp.diag(1, 1, 2)), is_physical_inertia(sp.diag(1, 1, 3))
    (True, False)
    """
    I = sp.Matrix(tensor)
    second_moments = I.trace() / 2 * sp.eye(3) - I
    return _semidefinite(I) and _semidefinite(second_moments)


def _non_negative(r: FieldReader, p: tuple, what: str) -> sp.Expr:
    value = r.expression(p)
    if value.is_negative:
        raise r.error(p, f"{what} must not be negative, got {sp.sstr(value)}",
                      hint="friction coefficients and rotor inertias are ≥ 0")
    return value


def link_friction(r: FieldReader, p: tuple) -> m.Friction:
    """``friction: {viscous: b, coulomb: fc}`` (each defaults to 0, at least one given)."""
    r.mapping(p, ("viscous", "coulomb"))
    if not r.get(p):
        raise r.error(p, "friction needs viscous and/or coulomb",
                      hint="e.g. friction: {viscous: b1, coulomb: fc1}")
    zero = sp.S.Zero
    return m.Friction(
        viscous=_non_negative(r, p + ("viscous",), "a viscous coefficient") if r.has(p + ("viscous",)) else zero,
        coulomb=_non_negative(r, p + ("coulomb",), "a Coulomb friction") if r.has(p + ("coulomb",)) else zero)


def link_motor(r: FieldReader, p: tuple) -> m.Motor:
    """``motor: {inertia: Im, ratio: n}`` (ratio defaults to 1: a direct drive)."""
    r.mapping(p, ("inertia", "ratio"), required=("inertia",))
    inertia = _non_negative(r, p + ("inertia",), "a rotor inertia")
    ratio = r.expression(p + ("ratio",)) if r.has(p + ("ratio",)) else sp.S.One
    if ratio.is_zero:
        raise r.error(p + ("ratio",), "a gear ratio cannot be 0",
                      hint="n is rotor turns per joint turn, e.g. 50; 1 for a direct drive")
    return m.Motor(inertia=inertia, ratio=ratio)
