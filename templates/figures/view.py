"""The view of a figure: an orthographic projection from above, x towards the reader on the
left, y to the right, z up (the textbook's view), and the light that shades the faces.
"""

from __future__ import annotations

import numpy as np

__all__ = ["View", "VIEW", "choose_view"]


class View:
    """Projects points (..., 3) to the drawing plane (..., 2) and gives their depth."""

    def __init__(self, azimuth_deg: float, elevation_deg: float):
        az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
        self.towards_viewer = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        self.right = np.array([-np.sin(az), np.cos(az), 0.0])
        self.up = np.cross(self.towards_viewer, self.right)
        light = self.towards_viewer + 0.6 * self.up - 0.4 * self.right
        self.light = light / np.linalg.norm(light)

    def project(self, points: np.ndarray) -> np.ndarray:
        points = np.asarray(points, dtype=float)
        return np.stack([points @ self.right, points @ self.up], axis=-1)

    def depth(self, points: np.ndarray) -> np.ndarray:
        """Larger is nearer the reader."""
        return np.asarray(points, dtype=float) @ self.towards_viewer

    def faces_reader(self, normals: np.ndarray) -> np.ndarray:
        return np.asarray(normals, dtype=float) @ self.towards_viewer > 1e-9

    def shade(self, normal: np.ndarray) -> float:
        """0.55 (turned away from the light) .. 1.0 (facing it)."""
        length = np.linalg.norm(normal)
        if length == 0:
            return 0.8
        return 0.55 + 0.45 * abs(float(normal @ self.light) / length)


VIEW = View(azimuth_deg=32.0, elevation_deg=24.0)


# other views tried, in order, when a robot's frames fall on one another in the first
_ROBOT_VIEWS = [View(az, el) for az, el in ((32, 24), (55, 24), (15, 28), (70, 20), (-25, 24),
                                             (120, 24), (32, 40), (145, 24))]


def _separation(view: View, points: np.ndarray, size: float) -> float:
    """The least ratio of drawn to true distance over pairs of distinct points."""
    drawn, worst = view.project(points), np.inf
    for i in range(len(points)):
        true = np.linalg.norm(points[i + 1:] - points[i], axis=1)
        seen = np.linalg.norm(drawn[i + 1:] - drawn[i], axis=1)
        apart = true > 1e-6 * size
        if apart.any():
            worst = min(worst, float((seen[apart] / true[apart]).min()))
    return worst


def choose_view(scene) -> View:
    """The textbook view; for a robot the first of a few views in which no two distinct
    joints or frame origins are drawn on top of each other (the best one otherwise)."""
    if scene.kind != "robot":
        return VIEW
    points = np.vstack([f.origin for f in scene.frames] + list(scene.links))
    scored = [(_separation(view, points, scene.size), -index, view)
              for index, view in enumerate(_ROBOT_VIEWS)]
    for score, _, view in scored:
        if score >= 0.4:
            return view
    return max(scored, key=lambda item: item[:2])[2]
