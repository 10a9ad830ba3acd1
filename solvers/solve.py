"""Dispatch an exercise to its solver: ``solve(load_exercise(path)) -> Solution``."""

from __future__ import annotations

from dataclasses import replace

from robodyn.solvers.exercise.model import BodyProblem, ConceptProblem, Exercise, RobotProblem
from robodyn.solvers.steps import Solution, Step
from robodyn.solvers.time_limit import stage

__all__ = ["solve", "solve_concept"]


def solve_concept(exercise: Exercise) -> Solution:
    """A concept exercise's solution is its model answer."""
    problem: ConceptProblem = exercise.problem  # type: ignore[assignment]
    return Solution(exercise=exercise, results={"answer": problem.answer},
                    steps=(Step("concept.answer", data={"text": problem.answer}),))


def solve(exercise: Exercise, *, form: str = "auto") -> Solution:
    """Solve any exercise; the solver is chosen by the problem's type. ``form`` (robots):
    ``auto``, ``readable`` or ``cse`` (see :func:`robodyn.solvers.robots.solver.solve_robot`)."""
    with stage(f"solving {exercise.id}"):
        return _dispatch(exercise, form)


def _dispatch(exercise: Exercise, form: str) -> Solution:
    if isinstance(exercise.problem, ConceptProblem):
        return solve_concept(exercise)
    if isinstance(exercise.problem, BodyProblem):
        from robodyn.solvers.bodies.solver import solve_body
        return solve_body(exercise)
    if isinstance(exercise.problem, RobotProblem):
        from robodyn.solvers.numeric_units import robot_in_units, robot_numeric_steps
        from robodyn.solvers.robots.solver import solve_robot
        solution = solve_robot(exercise, form)
        numeric = robot_in_units(exercise, solution.numeric)
        return replace(solution, numeric=numeric,
                       steps=robot_numeric_steps(exercise, solution.steps, numeric))
    raise TypeError(f"no solver for {type(exercise.problem).__name__}")
