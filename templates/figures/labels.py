"""Label placement: each label goes to the first of its candidate offsets where its rendered
box overlaps no label placed before it, stays inside the figure and covers no drawn line
(greedy; a label with no free place takes the one that costs least: overlapping a label or
leaving the figure costs far more than covering a line).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.transforms import Bbox

__all__ = ["Label", "place_labels", "candidate_offsets"]


@dataclass
class Label:
    """A text at ``anchor`` (data coordinates), moved by one of ``offsets`` (points)."""

    text: str
    anchor: tuple[float, float]
    offsets: list[tuple[float, float]]
    math: bool = False          # mathtext (only for text robodyn writes itself)
    colour: str = "#222222"
    size: float = 10.0


def candidate_offsets(direction, distances=(7.0, 11.0, 16.0, 23.0, 31.0)) -> list[tuple[float, float]]:
    """Offsets (points) around an anchor, those along ``direction`` (2-D) first."""
    direction = np.asarray(direction, dtype=float)
    norm = np.linalg.norm(direction)
    start = np.arctan2(direction[1], direction[0]) if norm > 1e-9 else np.pi / 4
    turns = [0, 1, -1, 2, -2, 3, -3, 4]
    return [(d * np.cos(start + t * np.pi / 4), d * np.sin(start + t * np.pi / 4))
            for d in distances for t in turns]


def _overlap(a, b) -> float:
    width = min(a.x1, b.x1) - max(a.x0, b.x0)
    height = min(a.y1, b.y1) - max(a.y0, b.y0)
    return max(width, 0.0) * max(height, 0.0)


def _outside(box, frame) -> float:
    return (max(frame.x0 - box.x0, 0) + max(box.x1 - frame.x1, 0)
            + max(frame.y0 - box.y0, 0) + max(box.y1 - frame.y1, 0))


def place_labels(ax, labels: list[Label], renderer, obstacles: np.ndarray,
                 gap: float = 1.5) -> list:
    """Add every label to ``ax`` (an annotation each); return the annotations. A label also
    keeps off the ``obstacles`` (data points along arrows and edges) where it can."""
    frame = ax.figure.bbox
    blocked = ax.transData.transform(obstacles) if len(obstacles) else np.zeros((0, 2))
    placed_boxes, artists = [], []
    for label in labels:
        artist = ax.annotate(label.text, xy=label.anchor, xytext=label.offsets[0],
                             textcoords="offset points", ha="center", va="center",
                             fontsize=label.size, color=label.colour, zorder=6,
                             annotation_clip=False)
        artist.set_parse_math(label.math)
        # the box's size does not depend on where it is: measure once, move it by arithmetic
        first = artist.get_window_extent(renderer)
        anchor = ax.transData.transform(label.anchor)
        points = ax.figure.dpi / 72.0
        best, best_cost = label.offsets[0], None
        for offset in label.offsets:
            centre = anchor + np.asarray(offset) * points
            box = Bbox.from_bounds(centre[0] - first.width / 2 - gap, centre[1] - first.height / 2 - gap,
                                   first.width + 2 * gap, first.height + 2 * gap)
            covered = ((blocked[:, 0] > box.x0) & (blocked[:, 0] < box.x1)
                       & (blocked[:, 1] > box.y0) & (blocked[:, 1] < box.y1)).sum()
            # another label's box or the frame's edge first, then the lines, are what to avoid
            cost = (1e4 * sum(_overlap(box, other) for other in placed_boxes)
                    + 1e4 * _outside(box, frame) + 150.0 * covered)
            if best_cost is None or cost < best_cost:
                best, best_cost = offset, cost
            if cost == 0:
                break
        artist.set_position(best)
        placed_boxes.append(artist.get_window_extent(renderer).padded(gap))
        artists.append(artist)
    return artists
