"""A custom body's region as a solid: the faces of its coordinate box, mapped to space.

The bounds (innermost first) map the unit cube s in [0, 1]^3 onto the region: the outermost
coordinate runs between its constant bounds, each inner one between bounds evaluated at the
outer ones. The six faces s_k = 0, 1 are the region's boundary; a face of no area (r = 0, the
pole) or one met twice (phi = 0 and phi = 2 pi: the seam of a full turn) is not a boundary and
is left out, with the edges that touch it.
"""

from __future__ import annotations

import numpy as np

from robodyn.solvers.exercise.model import Region
from robodyn.solvers.figure_geometry.numbers import numeric_function
from robodyn.solvers.figure_geometry.scene import Edge, Solid

__all__ = ["region_solid", "region_map"]

_STEPS = {"phi": 41, "theta": 17}     # samples along a coordinate (an angle needs more)
_OTHER_STEPS = 9


def region_map(region: Region, values):
    """A function (s1, s2, s3) arrays in [0, 1] -> (..., 3) cartesian points of the region."""
    variables = tuple(bound[0] for bound in region.bounds)
    limits = [(numeric_function(low, variables, values), numeric_function(high, variables, values))
              for _, low, high in region.bounds]

    def to_space(*fractions):
        coordinates = [None, None, None]
        for k in (2, 1, 0):                        # outermost first
            known = [c if c is not None else np.zeros_like(fractions[k]) for c in coordinates]
            low, high = limits[k][0](*known), limits[k][1](*known)
            coordinates[k] = low + fractions[k] * (high - low)
        named = {symbol.name: value for symbol, value in zip(variables, coordinates)}
        return _cartesian(region.coordinates, named)
    return to_space


def _cartesian(system: str, c: dict) -> np.ndarray:
    if system == "cartesian":
        return np.stack([c["x"], c["y"], c["z"]], axis=-1)
    if system == "cylindrical":
        return np.stack([c["r"] * np.cos(c["phi"]), c["r"] * np.sin(c["phi"]), c["z"]], axis=-1)
    r, theta, phi = c["r"], c["theta"], c["phi"]
    return np.stack([r * np.sin(theta) * np.cos(phi), r * np.sin(theta) * np.sin(phi),
                     r * np.cos(theta)], axis=-1)


def _area(mesh: np.ndarray) -> float:
    d1 = mesh[1:, 1:] - mesh[:-1, :-1]
    d2 = mesh[:-1, 1:] - mesh[1:, :-1]
    return float(np.linalg.norm(np.cross(d1, d2), axis=-1).sum() / 2)


def _same(a: np.ndarray, b: np.ndarray, tolerance: float) -> bool:
    return a.shape == b.shape and (np.abs(a - b).max() < tolerance)


def region_solid(region: Region, values) -> Solid:
    to_space = region_map(region, values)
    curved = region.coordinates != "cartesian"
    grids = [np.linspace(0.0, 1.0, _STEPS.get(b[0].name, _OTHER_STEPS) if curved else _OTHER_STEPS)
             for b in region.bounds]
    faces = {}
    for k in range(3):
        u, v = [j for j in range(3) if j != k]
        for side in (0, 1):
            fractions = [None, None, None]
            fractions[u], fractions[v] = np.meshgrid(grids[u], grids[v], indexing="ij")
            fractions[k] = np.full(fractions[u].shape, float(side))
            faces[(k, side)] = to_space(*fractions)
    size = max(float(np.ptp(np.vstack([f.reshape(-1, 3) for f in faces.values()]), axis=0).max()), 1e-12)
    tolerance = 1e-6 * size
    kept = {key for key, mesh in faces.items() if _area(mesh) > 1e-4 * size * size}
    for k in range(3):   # a face met twice (the seam of a full turn) is inside the body
        if (k, 0) in kept and (k, 1) in kept and _same(faces[(k, 0)], faces[(k, 1)], tolerance):
            kept -= {(k, 0), (k, 1)}
    edges = []
    for k in range(3):   # the edge along s_k where the faces (a, sa) and (b, sb) meet
        a, b = [j for j in range(3) if j != k]
        for sa in (0, 1):
            for sb in (0, 1):
                if (a, sa) not in kept or (b, sb) not in kept:
                    continue
                fractions = [None, None, None]
                fractions[k] = grids[k]
                fractions[a], fractions[b] = np.full_like(grids[k], sa), np.full_like(grids[k], sb)
                points = to_space(*fractions)
                if float(np.ptp(points, axis=0).max()) > 1e-3 * size:
                    edges.append(Edge(points))
    return Solid(tuple(faces[key] for key in sorted(kept)), tuple(edges))
