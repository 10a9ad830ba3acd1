"""The geometry of an exercise's figure, in numbers: what to draw, where (drawing is in
``templates/figures``).

``figure_scene(solution)`` -> a :class:`~.scene.Scene` (solids as meshes and feature edges,
dimension marks, frames, point masses, robot links) or None when there is nothing to draw.
Numbers come from the exercise's ``values``; a symbol without a value gets a fixed size of its
own (:mod:`.numbers`), so a prism with a, b, c unequal is drawn unequal.
"""

from robodyn.solvers.figure_geometry.scene import Dimension, Edge, FrameMark, Scene, Solid
from robodyn.solvers.figure_geometry.bodies import body_scene
from robodyn.solvers.figure_geometry.robots import robot_scene

__all__ = ["figure_scene", "Scene", "Solid", "Edge", "Dimension", "FrameMark"]


def figure_scene(solution) -> Scene | None:
    """The scene of a body or robot exercise; None for a concept (nothing to draw)."""
    kind = solution.exercise.kind
    if kind == "robot":
        return robot_scene(solution.exercise.problem)
    if kind == "body":
        return body_scene(solution.exercise.problem, solution.results.get("center_of_mass"))
    return None
