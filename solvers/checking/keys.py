"""Solved exercises -> answer keys: what checking needs from each, as picklable data.

In: exercise files or folders (``--key``), each loaded and solved once. Out: an
:class:`AnswerKey` per exercise id: its symbols, results, numeric results, points per item,
joint variables and the known wrong tensors of each inertia path (``variants``: the tensor
at the centre of mass, another frame's, R^T I R, no or negative Steiner term). Each solve
runs as the stage ``solving <id>`` (named by ``solve``) of the command's time limit.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping

import sympy as sp

from robodyn.solvers.checking.departure import departures
from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.model import BodyProblem, Exercise, RobotProblem
from robodyn.solvers.steps import Solution

__all__ = ["AnswerKey", "build_key", "key_files", "load_keys"]


@dataclass(frozen=True)
class AnswerKey:
    """What checking needs from one solved exercise; plain data, so it pickles to workers.

    ``variants`` maps a whole path (``inertia.1``) to known wrong results, each a
    (diagnosis kind, data, matrix) triple: the tensor at the centre of mass, R^T I R...
    """

    id: str
    kind: str
    symbols: dict[str, sp.Symbol]
    results: dict[str, Any]
    numeric: dict[str, Any]
    points: dict[str, float]
    q: tuple[sp.Symbol, ...] = ()
    qd: tuple[sp.Symbol, ...] = ()
    revolute: frozenset = frozenset()
    units: dict[str, str] = field(default_factory=dict)
    variants: dict[str, tuple] = field(default_factory=dict)
    Mdot: Any = None
    qdd: tuple[sp.Symbol, ...] = ()
    partial: str = "terms"                  # the exercise's ``partial``: terms | entries | none
    follow_through: float = 1.0             # fraction of the points for a follow-through answer
    depends: dict[str, tuple[str, ...]] = field(default_factory=dict)   # result -> results it uses
    frames: dict[str, tuple] = field(default_factory=dict)   # body frame -> (R_C^F, origin or None, p_C^F or None)
    steiner_mass: Any = None                # the mass in the Steiner term of a body's frames
    values_si: dict = field(default_factory=dict)   # symbol -> its value in SI (numeric follow-through)
    departures: dict[str, Any] = field(default_factory=dict)   # result path -> departure.Departure (its step)
    tolerance: float | None = None          # the exercise's ``tolerance`` for numeric.<path> items
    item_tolerances: dict[str, float] = field(default_factory=dict)   # numeric item path -> tolerance

    def item_points(self, item: str) -> float:
        return float(self.points.get(item, 1))


def build_key(exercise: Exercise, solution: Solution) -> AnswerKey:
    """The answer key of a solved exercise."""
    symbols = dict(exercise.symbols)
    q: tuple = ()
    qd: tuple = ()
    qdd: tuple = ()
    frames: dict[str, tuple] = {}
    steiner_mass = None
    values_si: dict = {}
    revolute: frozenset = frozenset()
    units: dict[str, str] = {}
    results = _plain(solution.results)
    variants: dict[str, tuple] = {}
    mdot = None
    problem = exercise.problem
    if isinstance(problem, RobotProblem):
        links = problem.robot.links
        for link in links:
            symbols[link.qd.name] = link.qd
            symbols[link.qdd.name] = link.qdd
        q, qd = tuple(link.q for link in links), tuple(link.qd for link in links)
        qdd = tuple(link.qdd for link in links)
        revolute = frozenset(link.q for link in links if link.joint == "revolute")
        values_si = dict(problem.values)
        if isinstance(results.get("M"), sp.MatrixBase):
            M = results["M"]
            mdot = results.get("Mdot")
            if mdot is None:
                from robodyn.solvers.robots.matrix_form import mass_matrix_rate
                mdot = mass_matrix_rate(M, q, qd)
    elif isinstance(problem, BodyProblem):
        units = dict(problem.units)
        variants = _inertia_variants(problem, results)
        frames = {frame.name: (frame.R, frame.origin, frame.p_com) for frame in problem.frames}
        steiner_mass = problem.body.mass if problem.body.mass is not None else results.get("mass")
        values_si = _body_values(problem, results, solution.numeric)
    return AnswerKey(id=exercise.id, kind=exercise.kind, symbols=symbols, results=results,
                     numeric=_plain(solution.numeric), points=dict(exercise.points), q=q, qd=qd,
                     revolute=revolute, units=units, variants=variants, Mdot=mdot, qdd=qdd,
                     partial=exercise.grading.partial, follow_through=exercise.grading.follow_through,
                     depends=dict(exercise.grading.depends), frames=frames, steiner_mass=steiner_mass,
                     values_si=values_si, departures=departures(solution),
                     tolerance=exercise.grading.tolerance,
                     item_tolerances=dict(exercise.grading.item_tolerances))


def _plain(mapping: Mapping) -> dict:
    """Nested mappings as dicts (a MappingProxy does not pickle)."""
    return {key: _plain(value) if isinstance(value, Mapping) else value
            for key, value in mapping.items()}


def _body_values(problem: BodyProblem, results: dict, numeric: Mapping) -> dict:
    """The symbols' SI values; a mass symbol the file does not fix gets the body's mass."""
    from robodyn.solvers.expressions.units import unit_factor
    values = {symbol: quantity.si for symbol, quantity in problem.values.items()}
    mass = problem.body.mass
    if isinstance(mass, sp.Symbol) and mass not in values and "mass" in numeric:
        values[mass] = numeric["mass"] * unit_factor("mass", dict(problem.units))
    return values


def _inertia_variants(problem: BodyProblem, results: dict) -> dict[str, tuple]:
    """Common wrong tensors for each inertia path: other frames, R^T I R, no Steiner..."""
    tensors = results.get("inertia") or {}
    centre = results.get("inertia_com")
    if centre is None:
        return {}
    coms = results.get("center_of_mass_in") or {}
    mass = problem.body.mass if problem.body.mass is not None else results.get("mass")
    variants: dict[str, tuple] = {}
    for frame in problem.frames:
        name = frame.name
        found: list[tuple] = [("com_tensor", {"frame": name}, centre)]
        found += [("wrong_frame", {"frame": name, "other": other}, tensor)
                  for other, tensor in tensors.items() if other != name]
        p = coms.get(name)
        if p is not None and mass is not None:
            steiner = mass * ((p.T * p)[0, 0] * sp.eye(3) - p * p.T)
            R = frame.R
            found += [("rotation_transposed", {"frame": name}, sp.ImmutableMatrix(R.T * centre * R + steiner)),
                      ("no_steiner", {"frame": name}, sp.ImmutableMatrix(R * centre * R.T)),
                      ("steiner_sign", {"frame": name}, sp.ImmutableMatrix(R * centre * R.T - steiner))]
        variants[f"inertia.{name}"] = tuple(found)
    if tensors:
        variants["inertia_com"] = tuple(("wrong_frame", {"frame": "C", "other": other}, tensor)
                                        for other, tensor in tensors.items())
    return variants


def key_files(paths: Iterable[str | Path]) -> list[Path]:
    """Exercise files named or found in folders (recursively); answer files are skipped."""
    from robodyn.solvers.exercise.loader import exercise_files
    return exercise_files(paths, recursive=True, hint="--key takes exercise files or folders of them")


def load_keys(paths: Iterable[str | Path], cache: bool = True) -> dict[str, AnswerKey]:
    """Load and solve every exercise once (from the solution cache unless ``cache`` is
    False); an unreadable key raises ExerciseError."""
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.solution_cache import cached_solve
    keys: dict[str, AnswerKey] = {}
    sources: dict[str, Path] = {}
    for path in key_files(paths):
        exercise = load_exercise(path)
        if exercise.id in keys:
            raise ExerciseError("id", f"the exercise id {exercise.id!r} is also used by "
                                      f"{sources[exercise.id]}", file=str(path),
                                hint="each key needs its own id")
        keys[exercise.id] = build_key(exercise, cached_solve(exercise, cache=cache))   # names its stage
        sources[exercise.id] = path
    return keys
