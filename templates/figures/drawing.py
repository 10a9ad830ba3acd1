"""A scene (:mod:`robodyn.solvers.figure_geometry`) drawn as line art on a plain 2-D axes: no
box, ticks or grid; faces lightly shaded far to near, edges solid where seen and dashed where
hidden, a removed part dashed, point masses as dots, dimension marks with arrows, each frame a
triad labelled x_F, y_F, z_F with {F} at its origin, labels placed apart (:mod:`.labels`).
"""

from __future__ import annotations

import re

import numpy as np
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.patches import FancyArrowPatch

from robodyn.solvers.figure_geometry.scene import Scene, Solid
from robodyn.templates.figures.labels import Label, candidate_offsets, place_labels
from robodyn.templates.figures.view import View, choose_view

__all__ = ["draw_scene", "AXIS_COLOURS", "WIDTH_INCHES"]

AXIS_COLOURS = ("#c0392b", "#1e8449", "#2c6fbb")   # x red, y green, z blue
WIDTH_INCHES = 4.6
_FACE = np.array([0.80, 0.86, 0.93])                # light steel blue
_EDGE = "#2b2b2b"
_SIMPLE_NAME = re.compile(r"[A-Za-z0-9]{1,8}")


def _faces(ax, view: View, solids: tuple[Solid, ...]) -> None:
    """Every face of every solid that is kept, painted far to near in one collection; then
    the removed parts' faces, pale, so a hole reads as one."""
    _paint(ax, view, [s for s in solids if not s.removed], _FACE, 0.55, zorder=1)
    _paint(ax, view, [s for s in solids if s.removed], np.ones(3), 0.5, zorder=1.5)


def _paint(ax, view: View, solids, colour: np.ndarray, alpha: float, zorder: float) -> None:
    quads, depths, colours = [], [], []
    for solid in solids:
        for mesh in solid.meshes:
            corners = np.stack([mesh[:-1, :-1], mesh[1:, :-1], mesh[1:, 1:], mesh[:-1, 1:]], axis=2)
            for quad in corners.reshape(-1, 4, 3):
                normal = np.cross(quad[2] - quad[0], quad[3] - quad[1])
                if np.linalg.norm(normal) < 1e-14:
                    continue
                quads.append(view.project(quad))
                depths.append(float(view.depth(quad).mean()))
                # opaque, the colour seen through ``alpha`` over white: no seams between quads
                colours.append(1 - alpha * (1 - colour * view.shade(normal)))
    if not quads:
        return
    order = np.argsort(depths, kind="stable")
    shown = [colours[i] for i in order]
    ax.add_collection(PolyCollection([quads[i] for i in order], facecolors=shown, edgecolors=shown,
                                     linewidths=0.35, zorder=zorder))


def _runs(points: np.ndarray, seen: np.ndarray):
    """Consecutive stretches of a polyline with the same visibility: (points, seen)."""
    start = 0
    for i in range(1, len(points)):
        if i == len(points) - 1 or seen[i] != seen[start]:
            yield points[start:i + 1], bool(seen[start])
            start = i


def _turn(o, a, b) -> float:
    """> 0 when o -> a -> b turns left."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """The 2-D convex hull (closed polyline), Andrew's monotone chain."""
    pts = sorted(map(tuple, np.round(points, 12)))
    if len(pts) < 3:
        return np.array(pts)

    def half(sequence):
        chain = []
        for p in sequence:
            while len(chain) >= 2 and _turn(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]
    hull = half(pts) + half(pts[::-1])
    return np.array(hull + hull[:1])


def _edges(ax, view: View, solids: tuple[Solid, ...]) -> list[np.ndarray]:
    """Draw the edges and outlines; return the lines drawn solid (for the labels to avoid)."""
    seen_lines, hidden_lines, rods = [], [], []
    for solid in solids:
        for edge in solid.edges:
            if edge.normals is None:
                seen = np.ones(len(edge.points), dtype=bool)
            else:
                seen = view.faces_reader(edge.normals).any(axis=1)
            if len(edge.points) == 2:
                seen = np.array([seen.all()] * 2)
            if not solid.meshes:        # a rod: a bar, not an edge
                rods.append(view.project(edge.points))
                continue
            for run, visible in _runs(edge.points, seen):
                line = view.project(run)
                (seen_lines if visible and not solid.removed else hidden_lines).append(line)
        surface = [mesh.reshape(-1, 3) for mesh in solid.meshes]
        if surface:   # the outline (silhouette) of the solid
            hull = _convex_hull(view.project(np.vstack(surface)))
            (hidden_lines if solid.removed else seen_lines).append(hull)
    ax.add_collection(LineCollection(seen_lines, colors=_EDGE, linewidths=1.1, zorder=3,
                                     capstyle="round", joinstyle="round"))
    ax.add_collection(LineCollection(hidden_lines, colors=_EDGE, linewidths=0.8, zorder=2,
                                     linestyles=(0, (4, 3))))
    ax.add_collection(LineCollection(rods, colors="#7b8794", linewidths=4.0, zorder=2.8,
                                     capstyle="round"))
    return seen_lines + rods


def _arrow(ax, start, end, colour, width=1.3, style="-|>", zorder=4):
    ax.add_patch(FancyArrowPatch(tuple(start), tuple(end), arrowstyle=style, mutation_scale=9,
                                 color=colour, linewidth=width, shrinkA=0, shrinkB=0, zorder=zorder))


def _direction(vector) -> np.ndarray:
    norm = np.linalg.norm(vector)
    return np.asarray(vector) / norm if norm > 1e-9 else np.zeros(2)


def _frames(ax, view: View, scene: Scene, length: float, labels: list[Label],
            obstacles: list[np.ndarray]) -> list[np.ndarray]:
    tips = []
    for frame in scene.frames:
        origin = view.project(frame.origin)
        ax.plot(*origin, marker="o", markersize=3, color="#222222", zorder=5)
        screen_axes = []
        for column, colour in enumerate(AXIS_COLOURS):
            tip = view.project(frame.origin + length * frame.axes[:, column])
            tips.append(tip)
            screen_axes.append(tip - origin)
            if np.linalg.norm(tip - origin) > 1e-3 * length:
                _arrow(ax, origin, tip, colour)
            name = frame.name
            if _SIMPLE_NAME.fullmatch(name):
                text, math = "$%s_{%s}$" % ("xyz"[column], name), True
            else:   # a name from the file is text, never mathtext
                text, math = "%s_%s" % ("xyz"[column], name), False
            labels.append(Label(text, tuple(tip), candidate_offsets(_direction(tip - origin)),
                                math=math, colour=colour, size=12))
            obstacles.append(np.linspace(origin, tip, 8))
        away = -_direction(sum(_direction(v) for v in screen_axes))
        labels.append(Label("{%s}" % frame.name, tuple(origin), candidate_offsets(away, (10, 14, 19, 26, 34)),
                            size=12))
    return tips


def _along(line: np.ndarray, step: float) -> np.ndarray:
    """Points every ``step`` along a polyline."""
    pieces = [line[:1]]
    for a, b in zip(line[:-1], line[1:]):
        count = max(int(np.linalg.norm(b - a) / step), 1)
        pieces.append(a + np.outer(np.arange(1, count + 1) / count, b - a))
    return np.vstack(pieces)


def _solid_points(scene: Scene, index: int) -> np.ndarray:
    solid = scene.solids[index] if index < len(scene.solids) else None
    parts = [] if solid is None else [m.reshape(-1, 3) for m in solid.meshes] + [e.points for e in solid.edges]
    return np.vstack(parts) if parts else scene.points()


def _dimensions(ax, view: View, scene: Scene, labels: list[Label], obstacles: list[np.ndarray],
                text_of) -> list[np.ndarray]:
    ends = []
    centre = view.project(scene.points()).mean(axis=0)
    for mark in scene.dimensions:
        start, end = view.project(mark.start), view.project(mark.end)
        out = _direction(view.project(mark.outward))
        if np.linalg.norm(out) == 0 and np.linalg.norm(mark.outward) > 0:
            out = _direction((start + end) / 2 - centre)
        if np.linalg.norm(mark.outward) > 0:      # a length: beside the body, extension lines
            along = _direction(end - start)
            out = _direction(out - (out @ along) * along)
            if not out.any():                     # pulled along itself: off the body's centre
                out = np.array([-along[1], along[0]])
                out = out if out @ ((start + end) / 2 - centre) >= 0 else -out
            feet = (start, end) if mark.feet is None else tuple(view.project(f) for f in mark.feet)
            outline = view.project(_solid_points(scene, mark.solid))   # just outside its solid
            level = max(max(float(f @ out) for f in feet), float((outline @ out).max())) + 0.07 * scene.size
            a, b = (f + (level - float(f @ out)) * out for f in feet)
            for foot, head in zip(feet, (a, b)):
                ax.plot(*np.column_stack([foot + 0.015 * scene.size * out, head + 0.025 * scene.size * out]),
                        color="#555555", linewidth=0.6, zorder=3)
            _arrow(ax, a, b, "#333333", width=0.8, style="<|-|>")
        else:                                     # a radius: from the centre to the rim
            a, b = start, end
            out = _direction(np.array([-(b - a)[1], (b - a)[0]]))
            _arrow(ax, a, b, "#333333", width=0.8)
        ends += [a, b]
        text, math = text_of(mark.label)
        labels.append(Label(text, tuple((a + b) / 2), candidate_offsets(out, (9, 13, 18, 25)),
                            math=math, size=13))
        obstacles.append(np.linspace(a, b, 8))
    return ends


def _links(ax, view: View, scene: Scene) -> list[np.ndarray]:
    """Draw a robot's links and its base; return the links as drawn."""
    drawn = [view.project(path) for path in scene.links]
    for path in drawn:
        ax.plot(*path.T, color="#6b6b6b", linewidth=3.2, solid_capstyle="round",
                solid_joinstyle="round", zorder=2.5)
    if scene.kind == "robot" and scene.frames:      # the base: a ground line under frame {0}
        base = view.project(scene.frames[0].origin)
        half = 0.09 * scene.size
        ax.plot([base[0] - half, base[0] + half], [base[1], base[1]], color="#333333",
                linewidth=1.6, zorder=2)
        hatch = [[(base[0] + t, base[1]), (base[0] + t - 0.03 * scene.size, base[1] - 0.03 * scene.size)]
                 for t in np.linspace(-half + 0.03 * scene.size, half, 6)]
        ax.add_collection(LineCollection(hatch, colors="#333333", linewidths=0.8, zorder=2))
    return drawn


def _limits(figure, ax, points: np.ndarray, margin: float) -> None:
    """Tight limits around ``points`` with equal scales; the figure's height follows."""
    low, high = points.min(axis=0), points.max(axis=0)
    span = np.maximum(high - low, 1e-9)
    pad = margin * span.max()
    low, high, span = low - pad, high + pad, span + 2 * pad
    ratio = float(np.clip(span[1] / span[0], 0.55, 1.2))
    if span[1] / span[0] < ratio:        # too wide for the frame: grow the height
        grow = (ratio * span[0] - span[1]) / 2
        low[1], high[1] = low[1] - grow, high[1] + grow
    elif span[1] / span[0] > ratio:      # too tall: grow the width
        grow = (span[1] / ratio - span[0]) / 2
        low[0], high[0] = low[0] - grow, high[0] + grow
    figure.set_size_inches(WIDTH_INCHES, WIDTH_INCHES * ratio)
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])


def draw_scene(figure, scene: Scene, text_of) -> None:
    """Draw ``scene`` on ``figure`` (one axes filling it). ``text_of(expr)`` -> (label, is
    mathtext) for a dimension's expression."""
    ax = figure.add_axes((0, 0, 1, 1))
    ax.set_axis_off()
    ax.set_aspect("equal", adjustable="datalim")
    view = choose_view(scene)
    links = _links(ax, view, scene)
    _faces(ax, view, scene.solids)
    drawn = _edges(ax, view, scene.solids)
    for point in scene.masses:
        ax.plot(*view.project(point), marker="o", markersize=6, color="#222222", zorder=5)
    labels: list[Label] = []
    obstacles = [_along(line, 0.02 * scene.size) for line in drawn + links]   # lines labels keep off
    triad = (0.28 if scene.kind == "body" else 0.13) * scene.size
    extent = [view.project(scene.points())]
    extent += [np.array(_dimensions(ax, view, scene, labels, obstacles, text_of)).reshape(-1, 2)]
    extent += [np.array(_frames(ax, view, scene, triad, labels, obstacles)).reshape(-1, 2)]
    _limits(figure, ax, np.vstack(extent), margin=0.1)
    ax.set_aspect("equal", adjustable="box")
    place_labels(ax, labels, figure.canvas.get_renderer(),
                 obstacles=np.vstack(obstacles) if obstacles else np.zeros((0, 2)))
