"""A student's solution without solving again: the exercise's symbolic solution, solved once,
with the numbers recomputed at the student's values.

In: the symbolic :class:`~robodyn.solvers.steps.Solution` of an exercise (its own file, e.g.
from the solution cache) and the exercise for one student
(:func:`~robodyn.solvers.variants.apply.apply_variant`). Out: the solution of that student's
exercise: the same results and symbolic steps, ``numeric`` and the "Numerical values" steps at
the student's numbers, exactly what solving the student's exercise gives (tests check it).
The solvers' own numeric functions do the work: a body's :func:`numeric_results` (with the
mass integral read from its step), a robot's :func:`at_state` / values substitution and
:func:`robot_in_units`. A solution in CSE form, a composite body or a point mass is solved
again instead (``solve``: always right, only slower).

:func:`variant_numbers` is the costly part alone; :func:`with_numbers` puts it into the
symbolic solution.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Mapping

import sympy as sp

from robodyn.solvers.exercise.model import BodyProblem, Exercise, RobotProblem
from robodyn.solvers.steps import Solution, Step

__all__ = ["variant_solution", "variant_numbers", "with_numbers", "split_numeric", "prepare"]

Numbers = tuple[dict, tuple[Step, ...]] | Solution


def variant_solution(symbolic: Solution, exercise: Exercise, prepared: dict | None = None) -> Solution:
    """``exercise`` (a student's) solved by reusing ``symbolic`` (the same exercise's);
    ``prepared``: :func:`prepare` of the exercise, when many students are solved."""
    return with_numbers(symbolic, exercise, variant_numbers(symbolic, exercise, prepared))


def prepare(symbolic: Solution, exercise: Exercise) -> dict | None:
    """A robot's results at its state with every value that no student changes already put in
    (exact), so each student's numbers substitute into much smaller expressions, and every
    entry that no varied parameter reaches already a number (the solver's own
    :func:`~robodyn.solvers.robots.numbers.number`); None when there is nothing to prepare.
    Exact substitution in two steps is the same value as in one, so the numbers are the
    solver's own."""
    from robodyn.solvers.expressions.numbers import as_sympy
    from robodyn.solvers.robots.numbers import number, state_mapping
    problem = exercise.problem
    if not isinstance(problem, RobotProblem) or problem.state is None or exercise.variants is None:
        return None
    varied = set(exercise.variants.names)
    fixed = {name: value for name, value in state_mapping(problem.robot, problem.values, problem.state).items()
             if name not in varied}

    def put(x):
        if isinstance(x, bool) or x in (sp.true, sp.false):
            return x
        if isinstance(x, Mapping):
            return {k: put(v) for k, v in x.items()}
        if isinstance(x, sp.MatrixBase):
            matrix = sp.ImmutableMatrix(x.rows, x.cols, [put(e) for e in x])
            return matrix if matrix.free_symbols else _Ready(matrix)
        x = as_sympy(x)
        x = x.xreplace({s: fixed[s.name] for s in x.free_symbols if s.name in fixed})
        return x if x.free_symbols else number(x, {})

    return {key: put(value) for key, value in symbolic.results.items() if key != "cse"}


def variant_numbers(symbolic: Solution, exercise: Exercise, prepared: dict | None = None) -> Numbers:
    """(``numeric``, the numeric steps) of the student's exercise; or its whole solution
    when the symbolic one cannot be reused."""
    problem = exercise.problem
    if isinstance(problem, BodyProblem) and problem.body.shape not in ("composite", "point"):
        return _body(symbolic, exercise)
    if isinstance(problem, RobotProblem) and not any(s.key.startswith("fast.") for s in symbolic.steps):
        return _robot(symbolic, exercise, prepared)
    from robodyn.solvers.solve import solve
    return solve(exercise)


def with_numbers(symbolic: Solution, exercise: Exercise, numbers: Numbers) -> Solution:
    if isinstance(numbers, Solution):
        return numbers
    numeric, numeric_steps = numbers
    kind = "body" if isinstance(exercise.problem, BodyProblem) else "robot"
    steps = tuple(s for s in symbolic.steps if not _numeric_step(s.key, kind)) + tuple(numeric_steps)
    return replace(symbolic, exercise=exercise, steps=steps, numeric=numeric)


def _body(symbolic: Solution, exercise: Exercise):
    from robodyn.solvers.bodies.solver import numeric_results, numeric_steps
    problem = exercise.problem
    mass_step = next(s for s in symbolic.steps if s.key == "body.mass.integral")
    mass_integral = mass_step.forms[-1]
    mass_symbolic = problem.body.mass if problem.body.mass is not None else mass_integral
    numeric = numeric_results(problem, dict(symbolic.results), mass_integral, mass_symbolic)
    return numeric, tuple(numeric_steps(problem, numeric))


def _robot(symbolic: Solution, exercise: Exercise, prepared: dict | None = None):
    from robodyn.solvers.numeric_units import robot_in_units, robot_numeric_steps
    from robodyn.solvers.robots.numbers import at_state, state_mapping, state_steps
    problem = exercise.problem
    results = dict(symbolic.results)
    steps: list[Step] = []
    if problem.state is not None:
        named = state_mapping(problem.robot, problem.values, problem.state)
        numeric = at_state(results, named) if prepared is None else _at_state(prepared, named)
        steps = state_steps(problem.robot, problem.state, numeric)
    else:
        from robodyn.solvers.robots.solver import numeric_at_values
        numeric = numeric_at_values(results, problem.values, problem.robot) if problem.values else {}
    numeric = robot_in_units(exercise, numeric)
    return numeric, robot_numeric_steps(exercise, tuple(steps), numeric)


class _Ready:
    """A prepared matrix that is numbers already (the same for every student)."""

    __slots__ = ("value",)

    def __init__(self, value):
        self.value = value


def _at_state(prepared: dict, named: dict) -> dict:
    """:func:`~robodyn.solvers.robots.numbers.at_state` of :func:`prepare`-d results: the
    entries already numbers are kept."""
    from robodyn.solvers.robots.numbers import number

    def put(x):
        if isinstance(x, _Ready):   # a matrix no varied parameter reaches, already numbers
            return x.value
        if isinstance(x, sp.MatrixBase):
            return sp.ImmutableMatrix(x.rows, x.cols, [put(e) for e in x])
        if isinstance(x, sp.Float) or isinstance(x, bool) or x in (sp.true, sp.false):
            return x
        if isinstance(x, Mapping):
            return {k: put(v) for k, v in x.items()}
        return number(x, named)

    return {key: put(value) for key, value in prepared.items()}


def _numeric_step(key: str, kind: str) -> bool:
    return key == f"section.{kind}.numeric" or key.startswith(f"{kind}.numeric.")


def split_numeric(solution: Solution) -> tuple[Solution, Solution]:
    """(the solution without its "Numerical values" section, only that section): the first
    is the same for every student, the second is what their numbers change."""
    kind = "body" if isinstance(solution.exercise.problem, BodyProblem) else "robot"
    numeric = tuple(s for s in solution.steps if _numeric_step(s.key, kind))
    rest = tuple(s for s in solution.steps if not _numeric_step(s.key, kind))
    return replace(solution, steps=rest), replace(solution, steps=numeric, notes=())
