"""Loading of a robot exercise: the DH table's links, gravity, tool, tool wrench, values, state.

Called by :func:`robodyn.solvers.exercise.loader.load_exercise` once the top-level keys and
``want`` are read (dynamics needs every link's mass, com and inertia). Angles are converted
to radians exactly; DH lengths, masses, centres of mass, principal inertias and the drive
coefficients are marked positive, joint variables never. A link's physical data are read
and checked by :mod:`~robodyn.solvers.exercise.link_data`, the numbers (``values`` with
units, ``state``) by :mod:`~robodyn.solvers.exercise.robot_values`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import sympy as sp

from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.abbreviations import check_abbreviation_clash
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.exercise.link_data import link_friction, link_inertia, link_mass, link_motor
from robodyn.solvers.exercise.robot_values import robot_state, robot_values
from robodyn.solvers.exercise.load_units import ROBOT_UNIT_KINDS, read_units

if TYPE_CHECKING:
    from robodyn.solvers.exercise.loader import SymbolRoles

__all__ = ["robot_problem"]

_LINK_KEYS = ("joint", "q", "alpha", "a", "d", "theta", "offset", "mass", "com", "inertia",
              "friction", "motor")


def robot_problem(r: FieldReader, roles: SymbolRoles, want: tuple[str, ...]) -> m.RobotProblem:
    """The :class:`RobotProblem` of the file read by ``r``; ``want`` is already read."""
    if not r.has(("robot",)):
        raise r.error((), "missing key 'robot'", hint="describe the robot: convention, links")
    robot = _robot(r, roles, needs_dynamics=bool(set(want) - {"kinematics", "jacobians"}))
    check_abbreviation_clash(r, robot)
    method = r.string(("method",), m.METHODS) if r.has(("method",)) else "newton-euler"
    values = robot_values(r, robot) if r.has(("values",)) else {}
    state = robot_state(r, robot, values) if r.has(("state",)) else None
    return m.RobotProblem(robot=robot, method=method, want=want, values=values, state=state,
                          units=read_units(r, ROBOT_UNIT_KINDS))


def _robot(r: FieldReader, roles: SymbolRoles, needs_dynamics: bool) -> m.Robot:
    p = ("robot",)
    r.mapping(p, ("convention", "angles", "gravity", "links", "tool", "tool_wrench"),
              required=("links",))
    convention = r.string(p + ("convention",), ("modified", "standard")) \
        if r.has(p + ("convention",)) else "modified"
    angles = r.string(p + ("angles",), ("degrees", "radians")) if r.has(p + ("angles",)) else "degrees"
    rows = r.sequence(p + ("links",))
    if not rows:
        raise r.error(p + ("links",), "a robot needs at least one link")
    links = tuple(_link(r, p + ("links", i), i + 1, angles, roles, needs_dynamics) for i in range(len(rows)))
    names = [link.q.name for link in links]
    for i, name in enumerate(names):
        if names.index(name) != i:
            raise r.error(p + ("links", i, "q"), f"joint variable '{name}' is used by two joints")
    if r.has(p + ("gravity",)):
        gravity = r.vector(p + ("gravity",))
    else:
        gravity = sp.ImmutableMatrix([0, 0, -r.symbol("g")])
    for entry in gravity:
        coefficient, rest = entry.as_coeff_Mul()
        if isinstance(rest, sp.Symbol):
            roles.mark_positive(rest)
    tool = _tool(r, p + ("tool",), angles) if r.has(p + ("tool",)) else None
    if tool is not None:
        roles.mark_positive(tool.a, tool.d)
    force = moment = sp.ImmutableMatrix([0, 0, 0])
    if r.has(p + ("tool_wrench",)):
        wp = p + ("tool_wrench",)
        r.mapping(wp, ("f", "n"))
        if r.has(wp + ("f",)):
            force = r.vector(wp + ("f",))
        if r.has(wp + ("n",)):
            moment = r.vector(wp + ("n",))
    return m.Robot(convention=convention, links=links, gravity=gravity, tool=tool, angles=angles,
                   tool_force=force, tool_moment=moment)


def _angle(r: FieldReader, path: tuple, angles: str) -> sp.Expr:
    value = r.expression(path)
    if angles == "radians":
        return value
    if value.free_symbols:
        raise r.error(path, "with angles: degrees an angle must be a number",
                      hint="write the number of degrees, or set 'angles: radians' in robot")
    return value * sp.pi / 180  # the parser reads decimals exactly, so this stays exact


def _link(r: FieldReader, p: tuple, index: int, angles: str, roles: SymbolRoles,
          needs_dynamics: bool) -> m.Link:
    row = r.mapping(p, _LINK_KEYS, required=("joint",))
    joint = r.string(p + ("joint",), ("revolute", "prismatic"))
    variable_field = "theta" if joint == "revolute" else "d"
    if variable_field in row:
        raise r.error(p + (variable_field,),
                      f"for a {joint} joint {variable_field} is the joint variable q (plus offset)",
                      hint=f"remove '{variable_field}'; name the variable with 'q' and shift it with 'offset'")
    q_name = r.string(p + ("q",)) if "q" in row else ("theta" if joint == "revolute" else "d") + str(index)
    q = r.expression(p + ("q",)) if "q" in row else r.symbol(q_name)
    if not isinstance(q, sp.Symbol):
        raise r.error(p + ("q",), "the joint variable must be a plain name", hint="e.g. q: theta2")
    roles.joint.add(q.name)
    zero = sp.Integer(0)
    alpha = _angle(r, p + ("alpha",), angles) if "alpha" in row else zero
    a = r.expression(p + ("a",)) if "a" in row else zero
    if joint == "revolute":
        offset = _angle(r, p + ("offset",), angles) if "offset" in row else zero
        d = r.expression(p + ("d",)) if "d" in row else zero
        theta = q + offset
        roles.mark_positive(d)
    else:
        offset = r.expression(p + ("offset",)) if "offset" in row else zero
        theta = _angle(r, p + ("theta",), angles) if "theta" in row else zero
        d = q + offset
    roles.mark_positive(a)
    for key in ("mass", "com", "inertia"):
        if needs_dynamics and key not in row:
            raise r.error(p, f"missing key '{key}'",
                          hint="dynamics needs mass, com and inertia of every link")
    mass = link_mass(r, p + ("mass",)) if "mass" in row else zero
    com = r.vector(p + ("com",)) if "com" in row else sp.ImmutableMatrix([0, 0, 0])
    inertia = link_inertia(r, p + ("inertia",)) if "inertia" in row else sp.ImmutableMatrix(sp.zeros(3))
    friction = link_friction(r, p + ("friction",)) if "friction" in row else None
    motor = link_motor(r, p + ("motor",)) if "motor" in row else None
    roles.mark_positive(mass, *com, *inertia.diagonal())
    if friction is not None:
        roles.mark_positive(friction.viscous, friction.coulomb)
    if motor is not None:
        roles.mark_positive(motor.inertia, motor.ratio)
    return m.Link(joint=joint, q=q, alpha=alpha, a=a, d=d, theta=theta, offset=offset, mass=mass,
                  com=com, inertia=inertia, friction=friction, motor=motor)


def _tool(r: FieldReader, p: tuple, angles: str) -> m.Tool:
    r.mapping(p, ("alpha", "a", "d", "theta"))
    zero = sp.Integer(0)
    return m.Tool(
        alpha=_angle(r, p + ("alpha",), angles) if r.has(p + ("alpha",)) else zero,
        a=r.expression(p + ("a",)) if r.has(p + ("a",)) else zero,
        d=r.expression(p + ("d",)) if r.has(p + ("d",)) else zero,
        theta=_angle(r, p + ("theta",), angles) if r.has(p + ("theta",)) else zero,
    )
