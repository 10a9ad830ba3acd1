"""A body exercise's scene: each solid in its pose, its dimension marks, its frames ({C} at the
centre of mass and every frame of the file), its point masses.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from robodyn.solvers.exercise.model import Body, BodyProblem
from robodyn.solvers.figure_geometry import primitives
from robodyn.solvers.figure_geometry.numbers import figure_values, numeric
from robodyn.solvers.figure_geometry.regions import region_map, region_solid
from robodyn.solvers.figure_geometry.scene import Dimension, FrameMark, Scene, Solid

__all__ = ["body_scene"]

_LENGTH_COORDINATES = {"cartesian": ("x", "y", "z"), "cylindrical": ("r", "z"), "spherical": ("r",)}
_SLANT = np.radians(25.0)      # where a radius mark points (from +x, towards +y)


def _free_symbols(problem: BodyProblem, centre) -> set[sp.Symbol]:
    found: set[sp.Symbol] = set()

    def add(expr):
        if isinstance(expr, sp.Basic):
            found.update(expr.free_symbols)

    def add_body(body: Body):
        for expr in body.dimensions.values():
            add(expr)
        if body.region is not None:
            coordinates = {bound[0] for bound in body.region.bounds}
            for _, low, high in body.region.bounds:
                found.update((low.free_symbols | high.free_symbols) - coordinates)
        for part in body.parts:
            add(part.position)
            add(part.attitude)
            add_body(part.body)
    add_body(problem.body)
    for frame in problem.frames:
        add(frame.R)
        add(frame.origin)
        add(frame.p_com)
    add(centre)
    return found


def _mark(start, end, label, outward=(0, 0, 0), feet=None) -> Dimension:
    feet = None if feet is None else tuple(np.asarray(f, float) for f in feet)
    return Dimension(np.asarray(start, float), np.asarray(end, float), label,
                     np.asarray(outward, float), feet)


def _primitive(body: Body, values) -> tuple[Solid, list[Dimension]]:
    """A primitive's solid and dimension marks in its shape frame."""
    size = {key: float(numeric(expr, values)) for key, expr in body.dimensions.items()}
    label = body.dimensions
    slant = np.array([np.cos(_SLANT), np.sin(_SLANT), 0.0])
    if body.shape == "cuboid":
        x, y, z = (size[k] / 2 for k in ("x", "y", "z"))
        marks = [_mark((-x, y, -z), (x, y, -z), label["x"], (0, 1, -1)),
                 _mark((x, -y, -z), (x, y, -z), label["y"], (1, 0, -1)),
                 _mark((x, -y, -z), (x, -y, z), label["z"], (1, -1, 0))]
        return primitives.cuboid(2 * x, 2 * y, 2 * z), marks
    if body.shape == "cylinder":
        r, h = size["radius"], size["height"] / 2
        marks = [_mark((0, 0, h), r * slant + (0, 0, h), label["radius"]),
                 _mark((0, -r, -h), (0, -r, h), label["height"], (0, -1, 0))]
        return primitives.cylinder(r, 2 * h), marks
    if body.shape == "tube":
        inner, outer, h = size["inner_radius"], size["outer_radius"], size["height"] / 2
        turned = np.array([-slant[0], slant[1], 0.0])
        marks = [_mark((0, 0, h), outer * slant + (0, 0, h), label["outer_radius"]),
                 _mark((0, 0, h), inner * turned + (0, 0, h), label["inner_radius"]),
                 _mark((0, -outer, -h), (0, -outer, h), label["height"], (0, -1, 0))]
        return primitives.tube(inner, outer, 2 * h), marks
    if body.shape == "cone":
        r, h = size["radius"], size["height"]
        marks = [_mark((0, 0, 0), r * slant, label["radius"]),
                 _mark((0, -r, 0), (0, -r, h), label["height"], (0, -1, 0),
                       feet=((0, -r, 0), (0, 0, h)))]
        return primitives.cone(r, h), marks
    if body.shape == "sphere":
        r = size["radius"]
        return primitives.sphere(r), [_mark((0, 0, 0), r * slant, label["radius"])]
    if body.shape == "rod":
        h = size["length"] / 2
        return primitives.rod(2 * h), [_mark((0, 0, -h), (0, 0, h), label["length"], (1, 0, 0))]
    if body.shape == "custom":
        return region_solid(body.region, values), _region_marks(body, values)
    return Solid((), ()), []


def _region_marks(body: Body, values) -> list[Dimension]:
    """Marks for the region's lengths with constant bounds (r up to R, z from 0 to h...)."""
    region = body.region
    coordinates = {bound[0] for bound in region.bounds}
    to_space = region_map(region, values)
    marks = []
    for k, (symbol, low, high) in enumerate(region.bounds):
        if symbol.name not in _LENGTH_COORDINATES[region.coordinates]:
            continue
        if (low.free_symbols | high.free_symbols) & coordinates:
            continue
        label = high - low if low != 0 else high
        if not label.free_symbols:
            continue
        fractions = [np.array(0.5 if j != k else 0.0) for j in range(3)]
        start = to_space(*fractions)
        fractions[k] = np.array(1.0)
        end = to_space(*fractions)
        outward = np.zeros(3) if symbol.name == "r" else np.cross(end - start, (0, 0, 1.0))
        marks.append(_mark(start, end, label, outward))
    return marks


def _solids(body: Body, values) -> tuple[list[Solid], list[Dimension], list[np.ndarray]]:
    if body.shape == "point":
        return [], [], [np.zeros(3)]
    if body.shape != "composite":
        solid, marks = _primitive(body, values)
        return [solid], marks, []
    solids, marks, masses = [], [], []
    for part in body.parts:
        A = numeric(part.attitude, values).reshape(3, 3)
        position = numeric(part.position, values).reshape(3)
        if part.body.shape == "point":
            masses.append(position)
            continue
        solid, part_marks = _primitive(part.body, values)
        marks += [Dimension(position + A @ d.start, position + A @ d.end, d.label, A @ d.outward,
                            None if d.feet is None else tuple(position + A @ f for f in d.feet),
                            solid=len(solids))
                  for d in part_marks]
        solids.append(primitives.placed(solid, position, A, removed=part.remove))
    return solids, marks, masses


def _distinct(marks: list[Dimension]) -> tuple[Dimension, ...]:
    """One mark per label (two parts of radius R show R once)."""
    seen, kept = set(), []
    for mark in marks:
        if mark.label not in seen:
            seen.add(mark.label)
            kept.append(mark)
    return tuple(kept)


def body_scene(problem: BodyProblem, centre_of_mass) -> Scene | None:
    """The scene of a body; ``centre_of_mass``: the solution's (in shape coordinates)."""
    values = figure_values(problem, _free_symbols(problem, centre_of_mass))
    solids, marks, masses = _solids(problem.body, values)
    centre = numeric(centre_of_mass, values).reshape(3) if centre_of_mass is not None else np.zeros(3)
    frames = [FrameMark("C", centre, np.eye(3))]
    for frame in problem.frames:
        R = numeric(frame.R, values).reshape(3, 3)
        if frame.origin is not None:
            origin = numeric(frame.origin, values).reshape(3)
        else:
            origin = centre - R.T @ numeric(frame.p_com, values).reshape(3)
        frames.append(FrameMark(frame.name, origin, R.T))   # the frame's axes in shape coordinates
    scene = Scene("body", tuple(solids), _distinct(marks), tuple(frames), tuple(masses))
    points = scene.points()
    size = float(np.ptp(points, axis=0).max())
    if size <= 0:                                        # a lone point mass: a unit scene
        size = 1.0
    return Scene("body", scene.solids, scene.dimensions, scene.frames, scene.masses, size=size)
