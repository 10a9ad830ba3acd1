"""The body's frame changes (Steiner): its inertia tensor in other frames, by rotation and
the parallel-axis (Steiner) theorem, and back to the centre of mass.

With R = R_C^F (shape axes -> frame F's axes) and p = p_C^F (the centre of mass seen from F)::

    I^F = R I^C R^T + m (p^T p 1 - p p^T)            (tensor_in_frame)
    I^C = R^T (I^F - m (p^T p 1 - p p^T)) R          (tensor_at_com, "en sentido inverso")

>>> import sympy as sp
>>> m, a = sp.symbols("m a", positive=True)
>>> steiner_term(m, sp.ImmutableMatrix([a, 0, 0]))
Matrix([
[0,      0,      0],
[0, a**2*m,      0],
[0,      0, a**2*m]])
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.bodies.tidy import tidy

__all__ = ["steiner_term", "tensor_in_frame", "tensor_at_com", "com_in_frame"]


def steiner_term(mass: sp.Expr, p: sp.ImmutableMatrix) -> sp.ImmutableMatrix:
    """m (p^T p 1 - p p^T): what a shift of the reference point by p adds to a tensor."""
    return sp.ImmutableMatrix(mass * ((p.T * p)[0, 0] * sp.eye(3) - p * p.T))


def tensor_in_frame(inertia_com: sp.ImmutableMatrix, mass: sp.Expr, R: sp.ImmutableMatrix,
                    p_com: sp.ImmutableMatrix) -> sp.ImmutableMatrix:
    """I^F from the tensor at the centre of mass, the rotation R_C^F and p_C^F."""
    return sp.ImmutableMatrix(R * inertia_com * R.T + steiner_term(mass, p_com)).applyfunc(tidy)


def tensor_at_com(inertia_frame: sp.ImmutableMatrix, mass: sp.Expr, R: sp.ImmutableMatrix,
                  p_com: sp.ImmutableMatrix) -> sp.ImmutableMatrix:
    """The inverse: I^C from I^F (the check of the seed's exercise 8)."""
    return sp.ImmutableMatrix(R.T * (inertia_frame - steiner_term(mass, p_com)) * R).applyfunc(tidy)


def com_in_frame(center: sp.ImmutableMatrix, R: sp.ImmutableMatrix,
                 origin: sp.ImmutableMatrix) -> sp.ImmutableMatrix:
    """p_C^F = R (p_C - o_F) for a frame whose origin o_F is given in shape coordinates."""
    return sp.ImmutableMatrix(R * (center - origin)).applyfunc(tidy)
