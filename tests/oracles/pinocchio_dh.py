"""Pinocchio as an independent dynamics oracle for numeric DH robots.

In: a `DHRobot` (plain floats: a DH table, link masses, centres of mass and inertias about
the centre of mass in each link's own DH frame, gravity in the base frame) and numpy joint
states. Out: numpy arrays of tau, M, C, G computed by Pinocchio's own algorithms (RNEA,
CRBA, its Coriolis matrix), so robodyn's symbolic results can be checked against code
that shares nothing with them. Nothing from robodyn is imported here, on purpose.

Conventions (joint i's value: revolute theta_i = q_i + theta, prismatic d_i = q_i + d):

- modified (Craig): T_i^{i-1} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i);
  joint i acts along z_i and link i's frame is frame i.
- standard: T_i^{i-1} = RotZ(theta_i) TransZ(d_i) TransX(a_i) RotX(alpha_i); joint i acts
  along z_{i-1} and link i's frame i sits at the far end of the link.

Both are written as T_i^{i-1} = pre_i * Joint(q_i) * post_i, where Joint is a pure rotation
about or translation along z (Pinocchio's RZ / PZ joint). RotZ and TransZ commute with
each other and with that motion, so every constant z-part can go in `pre`. Pinocchio's
joint i placement is then post_{i-1} * pre_i, and link i's inertia, given in frame i, is
carried into the joint frame by post_i (identity in the modified convention).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

__all__ = [
    "DHLink",
    "DHRobot",
    "Tool",
    "build_model",
    "inverse_dynamics",
    "mass_matrix",
    "gravity_vector",
    "coriolis_matrix",
    "coriolis_times_qd",
    "link_placements",
    "tool_placement",
    "tool_jacobian",
    "rnea_with_tool_wrench",
    "armature_model",
]

CONVENTIONS = ("modified", "standard")
JOINT_TYPES = ("revolute", "prismatic")
TOOL_FRAME = "tool"

# A tool is (alpha, a, d, theta) of a fixed frame after the last link, in the robot's convention.
Tool = tuple[float, float, float, float]


@dataclass(frozen=True)
class DHLink:
    """One DH row plus the link's mass properties, all plain floats.

    `alpha`, `a` are alpha_{i-1}, a_{i-1} (modified) or alpha_i, a_i (standard); `d` is the
    constant d (revolute) or the offset added to q (prismatic); `theta` is the constant theta
    (prismatic) or the offset added to q (revolute). `com` is in the link's own DH frame and
    `inertia` is the 3x3 tensor about the centre of mass with axes parallel to that frame.
    """

    joint: str
    alpha: float
    a: float
    d: float
    theta: float
    mass: float = 0.0
    com: tuple[float, float, float] = (0.0, 0.0, 0.0)
    inertia: tuple[tuple[float, ...], ...] = ((0.0, 0.0, 0.0),) * 3

    def __post_init__(self):
        if self.joint not in JOINT_TYPES:
            raise ValueError(f"joint must be one of {JOINT_TYPES}, got {self.joint!r}")
        if self.mass < 0:
            raise ValueError(f"mass must be >= 0, got {self.mass}")
        if np.shape(self.com) != (3,):
            raise ValueError(f"com must have 3 entries, got {self.com!r}")
        inertia = np.asarray(self.inertia, dtype=float)
        if inertia.shape != (3, 3):
            raise ValueError(f"inertia must be 3x3, got shape {inertia.shape}")
        if not np.allclose(inertia, inertia.T, rtol=0, atol=1e-12):
            raise ValueError("inertia must be symmetric")


@dataclass(frozen=True)
class DHRobot:
    """A serial DH robot: `convention` ("modified" | "standard"), its links from the base
    out, and `gravity`, the gravitational acceleration in the base frame."""

    convention: str
    links: tuple[DHLink, ...]
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)

    def __post_init__(self):
        if self.convention not in CONVENTIONS:
            raise ValueError(f"convention must be one of {CONVENTIONS}, got {self.convention!r}")
        if len(self.links) == 0:
            raise ValueError("a robot needs at least one link")
        if np.shape(self.gravity) != (3,):
            raise ValueError(f"gravity must have 3 entries, got {self.gravity!r}")

    @property
    def n_joints(self) -> int:
        return len(self.links)


def _rot_x(angle: float) -> pin.SE3:
    return pin.SE3(pin.utils.rotate("x", angle), np.zeros(3))


def _rot_z(angle: float) -> pin.SE3:
    return pin.SE3(pin.utils.rotate("z", angle), np.zeros(3))


def _trans(x: float, y: float, z: float) -> pin.SE3:
    return pin.SE3(np.eye(3), np.array([x, y, z], dtype=float))


def _split(link: DHLink, convention: str) -> tuple[pin.SE3, pin.SE3]:
    """(pre, post) with T_i^{i-1} = pre * Joint(q) * post for this row."""
    z_part = _rot_z(link.theta) * _trans(0.0, 0.0, link.d)
    if convention == "modified":
        return _rot_x(link.alpha) * _trans(link.a, 0.0, 0.0) * z_part, pin.SE3.Identity()
    return z_part, _trans(link.a, 0.0, 0.0) * _rot_x(link.alpha)


def _tool_transform(tool: Tool, convention: str) -> pin.SE3:
    """The tool frame seen from the last link's frame (a constant DH row)."""
    alpha, a, d, theta = (float(v) for v in tool)
    if convention == "modified":
        return _rot_x(alpha) * _trans(a, 0.0, 0.0) * _rot_z(theta) * _trans(0.0, 0.0, d)
    return _rot_z(theta) * _trans(0.0, 0.0, d) * _trans(a, 0.0, 0.0) * _rot_x(alpha)


def build_model(robot: DHRobot, tool: Tool | None = None) -> pin.Model:
    """A Pinocchio model of `robot`: one RZ/PZ joint per link, joint names "joint<i>", an
    operational frame "link<i>" at each DH link frame i, and, if `tool` is given, an
    operational frame "tool" at the tool frame. Gravity is `robot.gravity`."""
    model = pin.Model()
    model.name = "dh_robot"
    parent = 0
    previous_post = pin.SE3.Identity()
    for index, link in enumerate(robot.links, start=1):
        pre, post = _split(link, robot.convention)
        joint_model = pin.JointModelRZ() if link.joint == "revolute" else pin.JointModelPZ()
        joint_id = model.addJoint(parent, joint_model, previous_post * pre, f"joint{index}")
        # The inertia is given in frame i; post maps frame i coordinates into the joint frame.
        in_link_frame = pin.Inertia(
            float(link.mass),
            np.asarray(link.com, dtype=float),
            np.asarray(link.inertia, dtype=float),
        )
        model.appendBodyToJoint(joint_id, post.act(in_link_frame), pin.SE3.Identity())
        model.addFrame(pin.Frame(f"link{index}", joint_id, post, pin.FrameType.OP_FRAME))
        parent, previous_post = joint_id, post
    if tool is not None:
        placement = previous_post * _tool_transform(tool, robot.convention)
        model.addFrame(pin.Frame(TOOL_FRAME, parent, placement, pin.FrameType.OP_FRAME))
    model.gravity.linear = np.asarray(robot.gravity, dtype=float)
    return model


def _vector(values, n: int, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=float).reshape(-1)
    if array.shape != (n,):
        raise ValueError(f"{name} must have {n} entries, got shape {np.shape(values)}")
    return array


def _matrix(values: np.ndarray, rows: int, columns: int) -> np.ndarray:
    # Pinocchio's Eigen-to-numpy conversion squeezes a one-column matrix to a vector.
    return np.array(values, dtype=float).reshape(rows, columns)


def inverse_dynamics(robot: DHRobot, q, qd, qdd, tool: Tool | None = None,
                     f_ext_tool=None) -> np.ndarray:
    """Joint torques/forces tau (N,) by Pinocchio's RNEA.

    `f_ext_tool = (f, n)` is the force and moment the tool EXERTS ON the environment,
    expressed in the tool frame (Craig's f_{N+1}, n_{N+1}); the environment pushes back
    with the opposite wrench, so tau gains J_tool^T [f; n] with the LOCAL tool Jacobian.
    Without `tool`, the wrench acts at the last link's frame.
    """
    n = robot.n_joints
    q, qd, qdd = (_vector(v, n, name) for v, name in ((q, "q"), (qd, "qd"), (qdd, "qdd")))
    if f_ext_tool is None:
        model = build_model(robot)
        return pin.rnea(model, model.createData(), q, qd, qdd).copy()
    force, moment = f_ext_tool
    wrench = np.concatenate([_vector(force, 3, "f"), _vector(moment, 3, "n")])
    model = build_model(robot, tool if tool is not None else (0.0, 0.0, 0.0, 0.0))
    data = model.createData()
    tau = pin.rnea(model, data, q, qd, qdd).copy()
    jacobian = _local_tool_jacobian(model, data, q)
    # Pinocchio orders twists as [linear; angular], matching [f; n].
    return tau + jacobian.T @ wrench


def mass_matrix(robot: DHRobot, q) -> np.ndarray:
    """Joint-space inertia matrix M(q) (N, N) by CRBA, symmetrized (CRBA fills the upper
    triangle only)."""
    model = build_model(robot)
    n = robot.n_joints
    upper = np.triu(_matrix(pin.crba(model, model.createData(), _vector(q, n, "q")), n, n))
    return upper + np.triu(upper, 1).T


def gravity_vector(robot: DHRobot, q) -> np.ndarray:
    """Gravity torques G(q) (N,)."""
    model = build_model(robot)
    q = _vector(q, robot.n_joints, "q")
    return pin.computeGeneralizedGravity(model, model.createData(), q).copy()


def coriolis_matrix(robot: DHRobot, q, qd) -> np.ndarray:
    """Pinocchio's Coriolis matrix C(q, qd) (N, N), with C qd the velocity torques and
    dM/dt - 2C skew-symmetric."""
    model = build_model(robot)
    n = robot.n_joints
    C = pin.computeCoriolisMatrix(model, model.createData(), _vector(q, n, "q"),
                                  _vector(qd, n, "qd"))
    return _matrix(C, n, n)


def coriolis_times_qd(robot: DHRobot, q, qd) -> np.ndarray:
    """Velocity torques C(q, qd) qd (N,) = nonlinear effects minus gravity."""
    model = build_model(robot)
    data = model.createData()
    n = robot.n_joints
    q, qd = _vector(q, n, "q"), _vector(qd, n, "qd")
    nle = pin.nonLinearEffects(model, data, q, qd).copy()
    return nle - pin.computeGeneralizedGravity(model, data, q)


def _frame_pose(model: pin.Model, q: np.ndarray, name: str) -> np.ndarray:
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    return data.oMf[model.getFrameId(name)].homogeneous.copy()


def link_placements(robot: DHRobot, q) -> list[np.ndarray]:
    """T_i^0 (4x4) of every DH link frame i = 1..N at configuration q."""
    model = build_model(robot)
    data = model.createData()
    pin.framesForwardKinematics(model, data, _vector(q, robot.n_joints, "q"))
    return [data.oMf[model.getFrameId(f"link{i}")].homogeneous.copy()
            for i in range(1, robot.n_joints + 1)]


def tool_placement(robot: DHRobot, q, tool: Tool) -> np.ndarray:
    """T_tool^0 (4x4) of the tool frame at configuration q."""
    return _frame_pose(build_model(robot, tool), _vector(q, robot.n_joints, "q"), TOOL_FRAME)


def tool_jacobian(robot: DHRobot, q, tool: Tool) -> np.ndarray:
    """Geometric Jacobian (6, N) of the tool frame, [linear; angular], expressed in the tool
    frame (Pinocchio's LOCAL)."""
    model = build_model(robot, tool)
    return _local_tool_jacobian(model, model.createData(), _vector(q, robot.n_joints, "q"))


def _local_tool_jacobian(model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
    jacobian = pin.computeFrameJacobian(model, data, q, model.getFrameId(TOOL_FRAME),
                                        pin.ReferenceFrame.LOCAL)
    return _matrix(jacobian, 6, model.nv)


def armature_model(robot: DHRobot, armature, tool: Tool | None = None) -> pin.Model:
    """`build_model` with Pinocchio's rotor inertias: ``model.armature`` (n² I_m per joint),
    which CRBA adds to the diagonal of M and RNEA to the torques (armature * qdd)."""
    model = build_model(robot, tool)
    model.armature = _vector(armature, robot.n_joints, "armature")
    return model


def rnea_with_tool_wrench(robot: DHRobot, q, qd, qdd, tool: Tool | None, f_tool, n_tool,
                          armature=None) -> np.ndarray:
    """tau by ``pin.rnea(model, data, q, v, a, fext)``: the environment's reaction -(f, n) to
    the wrench the tool EXERTS (tool frame), moved to the last joint's frame as fext."""
    n = robot.n_joints
    tool = tool if tool is not None else (0.0, 0.0, 0.0, 0.0)
    model = armature_model(robot, armature if armature is not None else np.zeros(n), tool)
    frame = model.frames[model.getFrameId(TOOL_FRAME)]
    fext = pin.StdVec_Force()
    for _ in range(model.njoints):
        fext.append(pin.Force.Zero())
    reaction = pin.Force(-_vector(f_tool, 3, "f"), -_vector(n_tool, 3, "n"))
    fext[frame.parentJoint] = frame.placement.act(reaction)
    q, qd, qdd = (_vector(v, n, name) for v, name in ((q, "q"), (qd, "qd"), (qdd, "qdd")))
    return pin.rnea(model, model.createData(), q, qd, qdd, fext).copy()
