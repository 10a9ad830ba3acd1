"""The unit of every numeric result: ``numeric_units`` beside ``numeric`` (docs/json-output.md).

A body's results are in its ``units:`` (one unit per result: mass, length for the centre of
mass, mass·length² or ``inertia`` for the tensors). A robot's entries are in the units of
their joints: τ_i (and G_i, the tool-wrench torque, the friction) is a torque for a revolute
joint and a force for a prismatic one; M_ij is an inertia, a mass·length or a mass as joints
i and j are both revolute, mixed or both prismatic; C_ij (and Ṁ_ij) the same per second.
Kinematic results are lengths where they are positions and dimensionless (``"1"``) elsewhere.

The kinds are data for :func:`robodyn.solvers.expressions.units.unit_of`; :func:`robot_in_units`
converts a robot's SI numbers into the exercise's units (a body's solver does it itself).
"""

from __future__ import annotations

import functools
from typing import Any, Mapping

import sympy as sp

from robodyn.solvers.exercise.model import BodyProblem, RobotProblem
from robodyn.solvers.expressions.units import unit_factor, unit_of
from robodyn.solvers.steps import Step

__all__ = ["numeric_kinds", "numeric_units", "robot_in_units", "robot_numeric_steps"]

_BODY_KINDS = {"mass": "mass", "center_of_mass": "length", "inertia_com": "inertia",
               "inertia": "inertia"}
_LIKE_TAU = ("tau", "G", "tool_wrench_torque", "friction")
_LIKE_M = ("M", "M_motor")
_LIKE_C = ("C", "Mdot", "Mdot_minus_2C")
_ENERGIES = ("kinetic_energy", "potential_energy", "lagrangian")


def _pair(first: str, second: str, suffix: str = "") -> str:
    kinds = {("revolute", "revolute"): "inertia", ("prismatic", "prismatic"): "mass"}
    return kinds.get((first, second), "mass_length") + suffix


def _robot_kind(key: str, value: Any, joints: tuple[str, ...]):
    """The kind of each entry of the robot result ``key`` (nested like ``value``), or None."""
    n = len(joints)
    if key in _LIKE_TAU:
        return ["torque" if joint == "revolute" else "force" for joint in joints]
    if key in _LIKE_M or key in _LIKE_C:
        suffix = "_rate" if key in _LIKE_C else ""
        return [[_pair(joints[i], joints[j], suffix) for j in range(n)] for i in range(n)]
    if key in _ENERGIES:
        return "energy"
    if not isinstance(value, Mapping):
        return None
    if key == "com0":
        return {name: ["length"] * 3 for name in value}
    if key in ("T", "T0"):
        grid = [["dimensionless"] * 3 + ["length"] for _ in range(3)] + [["dimensionless"] * 4]
        return {name: grid for name in value}
    if key == "Jv":
        row = ["length" if joint == "revolute" else "dimensionless" for joint in joints]
        return {name: [row] * 3 for name in value}
    if key in ("Jw", "Jw_link"):
        return {name: [["dimensionless"] * n] * 3 for name in value}
    return None


def numeric_kinds(exercise, numeric: Mapping[str, Any]) -> dict[str, Any]:
    """``{result: kind}`` for each numeric result with a unit (kinds per entry for robots)."""
    problem = exercise.problem
    kinds: dict[str, Any] = {}
    if isinstance(problem, BodyProblem):
        return {key: _BODY_KINDS[key] for key in numeric if key in _BODY_KINDS}
    if isinstance(problem, RobotProblem):
        joints = tuple(link.joint for link in problem.robot.links)
        for key in numeric:   # the value only for keys whose kind depends on it (no expanding)
            known = key in _LIKE_TAU or key in _LIKE_M or key in _LIKE_C or key in _ENERGIES
            kind = _robot_kind(key, None if known else numeric[key], joints)
            if kind is not None:
                kinds[key] = kind
    return kinds


def _map(kinds: Any, function) -> Any:
    if isinstance(kinds, str):
        return function(kinds)
    if isinstance(kinds, Mapping):
        return {name: _map(inner, function) for name, inner in kinds.items()}
    return [_map(inner, function) for inner in kinds]


def numeric_units(exercise, numeric: Mapping[str, Any]) -> dict[str, Any]:
    """``numeric_units`` of the JSON: each result's unit strings, nested as its entries."""
    units = dict(getattr(exercise.problem, "units", {}) or {})
    return {key: _map(kind, lambda k: unit_of(k, units))
            for key, kind in numeric_kinds(exercise, numeric).items()}


def _divide(value: Any, kinds: Any, units: dict[str, str]) -> Any:
    if isinstance(kinds, str):
        if isinstance(value, sp.MatrixBase):
            return value / unit_factor(kinds, units)
        return value / unit_factor(kinds, units) if isinstance(value, sp.Basic) else value
    if isinstance(kinds, Mapping):
        return {name: _divide(value[name], inner, units) for name, inner in kinds.items()}
    if isinstance(value, sp.MatrixBase):
        flat = [k for row in kinds for k in (row if isinstance(row, list) else [row])]
        entries = [_divide(entry, kind, units) for entry, kind in zip(value, flat)]
        return sp.ImmutableMatrix(value.rows, value.cols, entries)
    return value


def robot_in_units(exercise, numeric: Mapping[str, Any]) -> dict[str, Any]:
    """A robot's numeric results (SI) expressed in its ``units:``; unchanged without them."""
    units = dict(exercise.problem.units)
    kinds = numeric_kinds(exercise, numeric)
    lazy = hasattr(numeric, "mapped")   # results expanded on reading: keep them so
    if not units or all(unit_factor(kind, units) == 1 for kind in _flat(kinds.values())):
        return numeric if lazy else dict(numeric)
    if lazy:
        return numeric.mapped(functools.partial(_key_in_units, exercise))
    return {key: _divide(value, kinds[key], units) if key in kinds else value
            for key, value in numeric.items()}


def _key_in_units(exercise, key: str, value: Any) -> Any:
    """One numeric result in the exercise's units (for results converted on reading)."""
    return robot_in_units(exercise, {key: value})[key]


def _flat(kinds) -> set[str]:
    found: set[str] = set()
    for kind in kinds:
        if isinstance(kind, str):
            found.add(kind)
        else:
            found |= _flat(kind.values() if isinstance(kind, Mapping) else kind)
    return found


_STATE_UNITS = {"q": ("rad", "m"), "qd": ("rad/s", "m/s"), "qdd": ("rad/s^2", "m/s^2")}


def robot_numeric_steps(exercise, steps: tuple[Step, ...], numeric: Mapping[str, Any]) -> tuple[Step, ...]:
    """The "Numerical values" steps of a robot with the numbers of ``numeric`` (already in the
    exercise's units) and each entry's unit in ``data["unit"]``; the state in SI (as given,
    exact: rad or m, per second, per second squared)."""
    units = numeric_units(exercise, numeric)
    joints = tuple(link.joint for link in exercise.problem.robot.links)
    found = []
    for step in steps:
        name = step.key[len("robot.numeric."):] if step.key.startswith("robot.numeric.") else None
        if name is not None and name.startswith("state."):
            pair = _STATE_UNITS.get(name[len("state."):])
            if pair is not None:
                step = Step(step.key, step.labels, step.forms,
                            {**step.data, "unit": [pair[joint != "revolute"] for joint in joints]})
        elif name in numeric and name in units:
            step = Step(step.key, step.labels, (numeric[name],), {**step.data, "unit": units[name]})
        found.append(step)
    return tuple(found)
