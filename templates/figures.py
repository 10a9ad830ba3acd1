"""Figures: a robot in its zero configuration with its DH frames; a body with its frames.

In: a Solution (robots: ``results["T0"]``, frame name -> 4x4 transform from the base; bodies:
the shape, its dimensions, ``results["center_of_mass"]`` and the exercise's frames; a
composite's parts each in its pose, a removed part dashed, a point mass as a dot).
Out: SVG or PDF bytes (matplotlib, Agg, deterministic: no dates, fixed ids), or None when
there is nothing to draw (concept exercises, custom regions without frames).

Free symbols are drawn with the exercise's numeric ``values`` when it has them and 1
otherwise; joint variables are 0 (the zero configuration).
"""

from __future__ import annotations

import base64
import io
from typing import Any

import numpy as np
import sympy as sp

__all__ = ["figure_svg", "figure_pdf", "data_uri"]

_AXIS_COLOURS = ("#c0392b", "#27ae60", "#2c6fbb")   # x red, y green, z blue


def _numbers(solution) -> dict[sp.Symbol, Any]:
    problem = solution.exercise.problem
    values: dict[sp.Symbol, Any] = {}
    for symbol, value in getattr(problem, "values", {}).items():
        values[symbol] = getattr(value, "si", value)
    robot = getattr(problem, "robot", None)
    if robot is not None:
        values.update({q: 0 for q in robot.q})
    return values


def _numeric(expr, values) -> np.ndarray:
    if isinstance(expr, (list, tuple)):
        expr = sp.ImmutableMatrix(expr)
    elif isinstance(expr, (int, float)):
        return np.array(float(expr))
    expr = expr.subs(values)
    expr = expr.subs({s: 1 for s in expr.free_symbols})
    return np.array(expr.evalf(), dtype=float)


def _triad(ax, origin, axes, length, label):
    for column, colour in enumerate(_AXIS_COLOURS):
        tip = axes[:, column] * length
        ax.quiver(*origin, *tip, color=colour, linewidth=1.4, arrow_length_ratio=0.2)
    # parse_math=False: a frame name is text from the exercise file, never mathtext
    ax.text(*(origin + 0.12 * length), "{%s}" % label, fontsize=9, parse_math=False)


def _new_axes():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    matplotlib.rcParams["svg.hashsalt"] = "robodyn"
    figure = plt.figure(figsize=(4.8, 4.0))
    ax = figure.add_subplot(projection="3d")
    return figure, ax


def _finish(figure, ax, points: np.ndarray, floor: float = 0.5) -> None:
    """Equal axes around ``points``, at least ``floor`` either side (a body: its own size)."""
    low, high = points.min(axis=0), points.max(axis=0)
    centre, half = (low + high) / 2, max(float((high - low).max()) / 2, floor)
    for setter, middle in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(middle - half * 1.1, middle + half * 1.1)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    figure.tight_layout()


def _robot(solution):
    transforms = solution.results.get("T0")
    if not transforms:
        return None
    values = _numbers(solution)
    poses = [("0", np.eye(4))] + [(str(name), _numeric(T, values)) for name, T in transforms.items()]
    origins = np.array([pose[:3, 3] for _, pose in poses])
    reach = max(float(np.ptp(origins, axis=0).max()), 1.0)
    figure, ax = _new_axes()
    ax.plot(*origins.T, color="#555555", linewidth=3, marker="o", markersize=4)
    for name, pose in poses:
        _triad(ax, pose[:3, 3], pose[:3, :3], 0.18 * reach, name)
    _finish(figure, ax, origins)
    return figure


def _outline(body, values) -> list[np.ndarray]:
    """Polylines (n x 3, shape coordinates) that outline the body."""
    size = {key: float(_numeric(expr, values)) for key, expr in body.dimensions.items()}
    circle = np.linspace(0, 2 * np.pi, 49)
    ring = lambda r, z: np.column_stack([r * np.cos(circle), r * np.sin(circle), np.full_like(circle, z)])
    if body.shape == "cuboid":
        x, y, z = (size.get(k, 1.0) / 2 for k in ("x", "y", "z"))
        corners = np.array([[sx * x, sy * y, sz * z] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        edges = [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)]
        return [corners[[a, b]] for a, b in edges]
    if body.shape in ("cylinder", "tube"):
        h = size.get("height", 1.0) / 2
        radii = [size[k] for k in ("radius", "outer_radius", "inner_radius") if k in size] or [1.0]
        lines = [ring(r, z) for r in radii for z in (-h, h)]
        r = max(radii)
        lines += [np.array([[s * r, 0, -h], [s * r, 0, h]]) for s in (-1, 1)]
        return lines
    if body.shape == "cone":
        r, h = size.get("radius", 1.0), size.get("height", 1.0)
        return [ring(r, 0.0)] + [np.array([[s * r, 0, 0], [0, 0, h]]) for s in (-1, 1)] + \
               [np.array([[0, s * r, 0], [0, 0, h]]) for s in (-1, 1)]
    if body.shape == "sphere":
        r = size.get("radius", 1.0)
        great = ring(r, 0.0)
        return [great, great[:, [0, 2, 1]], great[:, [2, 0, 1]]]
    if body.shape == "rod":
        h = size.get("length", 1.0) / 2
        return [np.array([[0, 0, -h], [0, 0, h]])]
    return []


def _pieces(body, values) -> tuple[list[tuple[np.ndarray, bool]], list[np.ndarray]]:
    """(polyline in body coordinates, removed?) of the outline of a body or of each part of a
    composite, each placed by its pose (x = position + A x_part); and the point masses."""
    if body.shape == "point":
        return [], [np.zeros(3)]
    if body.shape != "composite":
        return [(line, False) for line in _outline(body, values)], []
    lines, points = [], []
    for part in body.parts:
        A = _numeric(part.attitude, values).reshape(3, 3)
        position = _numeric(part.position, values).reshape(3)
        if part.body.shape == "point":
            points.append(position)
        lines += [(position + line @ A.T, part.remove) for line in _outline(part.body, values)]
    return lines, points


def _body(solution):
    problem = solution.exercise.problem
    body = getattr(problem, "body", None)
    if body is None:
        return None
    values = _numbers(solution)
    pieces, masses = _pieces(body, values)
    lines = [line for line, _ in pieces]
    centre = solution.results.get("center_of_mass")
    centre = _numeric(centre, values).reshape(3) if centre is not None else np.zeros(3)
    frames = [("C", centre, np.eye(3))]
    for frame in problem.frames:
        R = _numeric(frame.R, values).reshape(3, 3)
        if frame.origin is not None:
            origin = _numeric(frame.origin, values).reshape(3)
        else:
            origin = centre - R.T @ _numeric(frame.p_com, values).reshape(3)
        frames.append((frame.name, origin, R.T))   # frame axes in shape coordinates
    if not lines and not masses and len(frames) == 1:
        return None
    points = np.vstack(lines + [f[1].reshape(1, 3) for f in frames] + [p.reshape(1, 3) for p in masses])
    reach = max(float(np.ptp(points, axis=0).max()), 1e-9)
    figure, ax = _new_axes()
    for line, removed in pieces:   # a removed part (a hole) dashed
        ax.plot(*line.T, color="#555555", linewidth=1.0 if removed else 1.2,
                linestyle="--" if removed else "-")
    for point in masses:
        ax.scatter(*point, color="#222222", s=28, depthshade=False)
    for name, origin, axes in frames:
        _triad(ax, origin, axes, 0.25 * reach, name)
    _finish(figure, ax, points, floor=0.5 if body.shape != "composite" else 0.55 * reach)
    return figure


def _figure(solution):
    kind = solution.exercise.kind
    if kind == "robot":
        return _robot(solution)
    if kind == "body":
        return _body(solution)
    return None


def _saved(solution, fmt: str, metadata: dict) -> bytes | None:
    figure = _figure(solution)
    if figure is None:
        return None
    import matplotlib.pyplot as plt
    buffer = io.BytesIO()
    figure.savefig(buffer, format=fmt, metadata=metadata)
    plt.close(figure)
    return buffer.getvalue()


def figure_svg(solution) -> bytes | None:
    """The exercise's figure as SVG bytes, or None."""
    return _saved(solution, "svg", {"Date": None, "Creator": None})


def figure_pdf(solution) -> bytes | None:
    """The exercise's figure as PDF bytes (for \\includegraphics), or None."""
    return _saved(solution, "pdf", {"CreationDate": None, "Creator": None, "Producer": None})


def data_uri(data: bytes, mime: str) -> str:
    """``data:<mime>;base64,...`` for embedding in HTML."""
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"
