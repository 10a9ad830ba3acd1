"""A robot exercise's scene: the arm at its state (the zero configuration when the exercise has
none), each DH frame, the links as polylines through the DH offsets, each joint a solid along
its axis (a cylinder for a revolute joint, a box for a prismatic one).

Modified DH (Craig): joint i sits at frame i's origin along z_i, and link i-1 runs a_{i-1}
along x_{i-1}, then d_i along z_i. Standard DH: joint i sits at frame i-1's origin along
z_{i-1}, and the link runs d_i along z_{i-1}, then a_i along x_i.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from robodyn.solvers.exercise.model import RobotProblem
from robodyn.solvers.figure_geometry import primitives
from robodyn.solvers.figure_geometry.numbers import figure_values, numeric
from robodyn.solvers.figure_geometry.scene import FrameMark, Scene
from robodyn.solvers.robots.dh import dh_rows, dh_transform, frame_names

__all__ = ["robot_scene", "frame_poses"]


def frame_poses(problem: RobotProblem) -> list[tuple[str, np.ndarray]]:
    """(name, 4x4 pose in {0}) of the base frame "0", every link frame and the tool frame."""
    robot = problem.robot
    rows = dh_rows(robot)
    free: set[sp.Symbol] = set()
    for row in rows:
        for expr in row:
            free.update(getattr(expr, "free_symbols", ()))
    values = figure_values(problem, free)
    poses, pose = [("0", np.eye(4))], np.eye(4)
    for name, row in zip(frame_names(robot), rows):
        numbers = [sp.Float(float(numeric(entry, values))) for entry in row]   # then cos, sin of numbers
        pose = pose @ np.array(dh_transform(robot.convention, *numbers), dtype=float)
        poses.append((name, pose))
    return poses


def _elbow(convention: str, before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """The corner of the link from frame ``before`` to frame ``after`` (see the module text)."""
    step = after[:3, 3] - before[:3, 3]
    axis = before[:3, 0] if convention == "modified" else before[:3, 2]
    return before[:3, 3] + float(axis @ step) * axis


def _joint_solid(joint: str, pose: np.ndarray, radius: float):
    """A revolute joint as a short cylinder, a prismatic one as a box, along the pose's z."""
    solid = (primitives.cylinder(radius, 2.6 * radius) if joint == "revolute"
             else primitives.cuboid(1.5 * radius, 1.5 * radius, 3.2 * radius))
    return primitives.placed(solid, pose[:3, 3], pose[:3, :3])


def robot_scene(problem: RobotProblem) -> Scene:
    robot = problem.robot
    poses = frame_poses(problem)
    matrices = [pose for _, pose in poses]
    path = [matrices[0][:3, 3]]
    for before, after in zip(matrices, matrices[1:]):
        path += [_elbow(robot.convention, before, after), after[:3, 3]]
    path = np.array(path)
    reach = max(float(np.ptp(path, axis=0).max()), 1e-9)
    radius = 0.045 * reach
    # joint i: at frame i (modified) or at frame i-1 (standard)
    joint_frames = range(1, len(robot.links) + 1) if robot.convention == "modified" else range(len(robot.links))
    solids = tuple(_joint_solid(link.joint, matrices[k], radius)
                   for link, k in zip(robot.links, joint_frames))
    frames = tuple(FrameMark(name, pose[:3, 3], pose[:3, :3]) for name, pose in poses)
    return Scene("robot", solids, frames=frames, links=(path,), size=reach,
                 convention=robot.convention)
