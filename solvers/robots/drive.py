"""The terms of τ beyond the links' rigid-body dynamics: tool wrench, rotor inertia, friction.

In: a :class:`~robodyn.solvers.exercise.model.Robot` (and its :class:`Kinematics`).
Out: each term on its own, so that results, documents and answers keep them apart:

    τ = (M(q) + M_m) q̈ + C(q, q̇) q̇ + G(q) + τ_f(q̇) + J_eᵀ(q) w

- :func:`tool_wrench_torque` -- J_eᵀ w, the torques that hold the wrench w = (f, n) the tool
  exerts on the environment (Craig's f_{N+1}, n_{N+1}, tool frame), J_e the geometric
  Jacobian of the tool frame in the base frame; None without a wrench;
- :func:`motor_matrix` -- M_m = diag(n_i² I_{m,i}), the rotor inertias reflected through the
  gears (Spong's and Craig's armature; Pinocchio's ``model.armature``); None without motors;
- :func:`friction_torque` -- τ_f,i = b_i q̇_i + f_{c,i} sgn(q̇_i); None without friction;
- :func:`drive_steps` -- the steps of M_m and τ_f and of τ with them.

M stays the links' inertia matrix (∂τ_links/∂q̈) and G the gravity torques τ(q, 0, 0) with
w = 0; M_m, τ_f and J_eᵀ w are the results ``M_motor``, ``friction`` and ``tool_wrench_torque``.
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.exercise.model import Robot
from robodyn.solvers.robots.dh import rotation, translation
from robodyn.solvers.robots.kinematics import Kinematics, angular_jacobian
from robodyn.solvers.steps import Step, section

__all__ = ["tool_wrench_torque", "motor_matrix", "friction_torque", "drive_torque",
           "drive_steps", "model_key"]


def tool_wrench_torque(robot: Robot, kin: Kinematics) -> sp.ImmutableMatrix | None:
    """J_eᵀ (f⁰, n⁰): the torques that hold the tool wrench, or None without one."""
    if not robot.has_wrench:
        return None
    Te = kin.T0[-1]
    Re, pe = rotation(Te), translation(Te)
    Jv = pe.jacobian(sp.Matrix(robot.q))
    Jw = angular_jacobian(robot, kin.axes0, len(robot.links) - 1)
    return sp.ImmutableMatrix(Jv.T * (Re * robot.tool_force) + Jw.T * (Re * robot.tool_moment))


def motor_matrix(robot: Robot) -> sp.ImmutableMatrix | None:
    """diag(n_i² I_{m,i}) (0 for a joint without motor), or None when no joint has one."""
    if not robot.has_motor:
        return None
    return sp.ImmutableMatrix(sp.diag(*[
        link.motor.ratio ** 2 * link.motor.inertia if link.motor is not None else sp.S.Zero
        for link in robot.links]))


def friction_torque(robot: Robot) -> sp.ImmutableMatrix | None:
    """(b_i q̇_i + f_{c,i} sgn(q̇_i))_i, or None when no joint has friction."""
    if not robot.has_friction:
        return None
    return sp.ImmutableMatrix([
        link.friction.viscous * link.qd + link.friction.coulomb * sp.sign(link.qd)
        if link.friction is not None else sp.S.Zero for link in robot.links])


def drive_torque(robot: Robot) -> sp.ImmutableMatrix | None:
    """M_m q̈ + τ_f (what the drive train adds to the links' τ), or None."""
    M_m, friction = motor_matrix(robot), friction_torque(robot)
    if M_m is None and friction is None:
        return None
    total = sp.zeros(len(robot.links), 1)
    if M_m is not None:
        total += M_m * sp.Matrix(robot.qdd)
    if friction is not None:
        total += friction
    return sp.ImmutableMatrix(total)


def model_key(robot: Robot, prefix: str) -> str:
    """``<prefix>`` plus the extra terms present (``.motor_friction_wrench``...): the key of
    a formula that writes exactly the terms this robot has."""
    present = [name for name, has in (("motor", robot.has_motor), ("friction", robot.has_friction),
                                      ("wrench", robot.has_wrench)) if has]
    return prefix + ("." + "_".join(present) if present else "")


def drive_steps(robot: Robot, links_tau: sp.MatrixBase | None, tau: sp.MatrixBase | None,
                tidy) -> list[Step]:
    """The drive-train section: M_m, τ_f and, given the links' τ, τ with both; [] without."""
    M_m, friction = motor_matrix(robot), friction_torque(robot)
    if M_m is None and friction is None:
        return []
    steps = [section("drive")]
    if M_m is not None:
        steps.append(Step("drive.motor", {}, (M_m,)))
    if friction is not None:
        steps.append(Step("drive.friction", {}, (friction,)))
    if links_tau is not None and tau is not None:
        key = "drive.tau." + "_".join(name for name, has in (("motor", M_m is not None),
                                                            ("friction", friction is not None)) if has)
        steps.append(Step(key, {}, (tidy(sp.ImmutableMatrix(tau)),)))
    return steps
