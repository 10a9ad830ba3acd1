"""The records of a figure's scene: plain numbers (numpy arrays), no sympy, no drawing.

Coordinates are those of the body's shape frame or of the robot's base frame {0}.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

__all__ = ["Edge", "Solid", "Dimension", "FrameMark", "Scene"]


@dataclass(frozen=True, eq=False)
class Edge:
    """A feature edge (n x 3 points). ``normals`` (n x 2 x 3): the outward normals of the two
    faces that meet along it, so a drawing can dash the stretches where both face away;
    None: always drawn as seen."""

    points: np.ndarray
    normals: np.ndarray | None = None


@dataclass(frozen=True, eq=False)
class Solid:
    """One solid: its faces as meshes (each n x m x 3 points), its feature edges; a removed
    one (a hole) is drawn dashed and unshaded."""

    meshes: tuple[np.ndarray, ...]
    edges: tuple[Edge, ...]
    removed: bool = False


@dataclass(frozen=True, eq=False)
class Dimension:
    """A dimension mark from ``start`` to ``end`` labelled with ``label`` (an expression of the
    file, e.g. ``b`` or ``R``); ``outward``: the direction it is pulled off the body (zero for a
    radius drawn inside); ``feet``: the body's points its extension lines start from (None:
    ``start`` and ``end`` themselves); ``solid``: the index of the solid it measures."""

    start: np.ndarray
    end: np.ndarray
    label: sp.Expr
    outward: np.ndarray
    feet: tuple[np.ndarray, np.ndarray] | None = None
    solid: int = 0


@dataclass(frozen=True, eq=False)
class FrameMark:
    """A frame: its name (text from the file), origin and axes (the columns of ``axes``)."""

    name: str
    origin: np.ndarray
    axes: np.ndarray


@dataclass(frozen=True, eq=False)
class Scene:
    """Everything a figure shows. ``kind``: body | robot; ``convention``: a robot's DH one;
    ``links``: a robot's links as polylines; ``size``: the scene's overall size (for the
    lengths of triads and arrows)."""

    kind: str
    solids: tuple[Solid, ...] = ()
    dimensions: tuple[Dimension, ...] = ()
    frames: tuple[FrameMark, ...] = ()
    masses: tuple[np.ndarray, ...] = ()
    links: tuple[np.ndarray, ...] = ()
    size: float = 1.0
    convention: str | None = None

    def points(self) -> np.ndarray:
        """Every point of the scene's geometry (solids, links, masses, frame origins)."""
        parts = [mesh.reshape(-1, 3) for solid in self.solids for mesh in solid.meshes]
        parts += [edge.points for solid in self.solids for edge in solid.edges]
        parts += list(self.links) + [p.reshape(1, 3) for p in self.masses]
        parts += [f.origin.reshape(1, 3) for f in self.frames]
        return np.vstack(parts) if parts else np.zeros((1, 3))
