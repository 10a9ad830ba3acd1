"""The primitive solids as meshes and feature edges, in their own shape frame (the contract's:
a cuboid, cylinder, tube, sphere and rod centred at the origin, a cone's base centred there,
apex at +z), then placed by a pose (x = position + A x_part).
"""

from __future__ import annotations

import numpy as np

from robodyn.solvers.figure_geometry.scene import Edge, Solid

__all__ = ["cuboid", "cylinder", "tube", "cone", "sphere", "rod", "placed"]

_AROUND = np.linspace(0.0, 2 * np.pi, 49)


def cuboid(x: float, y: float, z: float) -> Solid:
    half = np.array([x, y, z]) / 2
    meshes, edges = [], []
    for axis in range(3):
        u, v = [k for k in range(3) if k != axis]
        for sign in (-1, 1):
            grid = np.zeros((2, 2, 3))
            for i, su in enumerate((-1, 1)):
                for j, sv in enumerate((-1, 1)):
                    grid[i, j, axis], grid[i, j, u], grid[i, j, v] = sign * half[axis], su * half[u], sv * half[v]
            meshes.append(grid)
    for axis in range(3):   # 4 edges along each axis; their faces' normals are the other two
        u, v = [k for k in range(3) if k != axis]
        for su in (-1, 1):
            for sv in (-1, 1):
                ends = np.zeros((2, 3))
                ends[:, axis] = (-half[axis], half[axis])
                ends[:, u], ends[:, v] = su * half[u], sv * half[v]
                n1, n2 = np.zeros(3), np.zeros(3)
                n1[u], n2[v] = su, sv
                edges.append(Edge(ends, np.array([[n1, n2], [n1, n2]])))
    return Solid(tuple(meshes), tuple(edges))


def _ring(radius: float, z: float) -> np.ndarray:
    return np.column_stack([radius * np.cos(_AROUND), radius * np.sin(_AROUND), np.full_like(_AROUND, z)])


def _ring_edge(radius: float, z: float, cap_normal: np.ndarray, side_slope: float = 0.0,
               inward: bool = False) -> Edge:
    """A circle where a flat cap meets a side surface (normals: the cap's, the side's)."""
    side = np.column_stack([np.cos(_AROUND), np.sin(_AROUND), np.full_like(_AROUND, side_slope)])
    side = -side if inward else side
    normals = np.stack([np.broadcast_to(cap_normal, side.shape), side], axis=1)
    return Edge(_ring(radius, z), normals)


def _side(radius_low: float, radius_high: float, z_low: float, z_high: float) -> np.ndarray:
    rows = [_ring(radius_low, z_low), _ring(radius_high, z_high)]
    return np.stack(rows, axis=1)                 # 49 x 2 x 3


def _disc(radius_in: float, radius_out: float, z: float) -> np.ndarray:
    return np.stack([_ring(radius_in, z), _ring(radius_out, z)], axis=1)


def cylinder(radius: float, height: float) -> Solid:
    h = height / 2
    up, down = np.array([0, 0, 1.0]), np.array([0, 0, -1.0])
    return Solid((_side(radius, radius, -h, h), _disc(0, radius, h), _disc(0, radius, -h)),
                 (_ring_edge(radius, h, up), _ring_edge(radius, -h, down)))


def tube(inner: float, outer: float, height: float) -> Solid:
    h = height / 2
    up, down = np.array([0, 0, 1.0]), np.array([0, 0, -1.0])
    meshes = (_side(outer, outer, -h, h), _side(inner, inner, -h, h),
              _disc(inner, outer, h), _disc(inner, outer, -h))
    edges = (_ring_edge(outer, h, up), _ring_edge(outer, -h, down),
             _ring_edge(inner, h, up, inward=True), _ring_edge(inner, -h, down, inward=True))
    return Solid(meshes, edges)


def cone(radius: float, height: float) -> Solid:
    return Solid((_side(radius, 0.0, 0.0, height), _disc(0, radius, 0.0)),
                 (_ring_edge(radius, 0.0, np.array([0, 0, -1.0]), side_slope=radius / height),))


def sphere(radius: float) -> Solid:
    polar = np.linspace(0, np.pi, 25)[:, None]
    around = _AROUND[None, :]
    mesh = radius * np.stack([np.sin(polar) * np.cos(around), np.sin(polar) * np.sin(around),
                              np.cos(polar) * np.ones_like(around)], axis=-1)
    equator = _ring(radius, 0.0)
    normals = np.stack([equator / radius, equator / radius], axis=1)
    return Solid((mesh,), (Edge(equator, normals),))


def rod(length: float) -> Solid:
    h = length / 2
    return Solid((), (Edge(np.array([[0, 0, -h], [0, 0, h]])),))


def placed(solid: Solid, position: np.ndarray, attitude: np.ndarray, removed: bool = False) -> Solid:
    """The solid moved by x -> position + A x (its normals turned by A)."""
    move = lambda points: points @ attitude.T + position
    edges = tuple(Edge(move(e.points), None if e.normals is None else e.normals @ attitude.T)
                  for e in solid.edges)
    return Solid(tuple(move(mesh) for mesh in solid.meshes), edges, removed or solid.removed)
