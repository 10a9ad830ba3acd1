"""A class's variants: every student's numbers and solutions, each exercise solved once.

In: exercise files, the roster (:mod:`.roster`) and the seed. Out: :class:`ClassVariants`:
the table of numbers (``variants.json``'s content, roster order) and, per student, the
solutions of their exercises (:func:`~.solution.variant_solution`: the symbolic solution
reused, the numbers recomputed: :mod:`.student_numbers`). An exercise without
``variants:`` is the same for everyone.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.steps import Solution
from robodyn.solvers.variants.draw import draw_values
from robodyn.solvers.variants.student_numbers import student_solutions
from robodyn.solvers.variants.physical import base_subs
from robodyn.solvers.variants.quantities import Choice
from robodyn.solvers.variants.roster import Student

__all__ = ["ClassVariants", "StudentSheet", "class_variants"]


@dataclass(frozen=True)
class StudentSheet:
    student: Student
    solutions: tuple[Solution, ...]


@dataclass(frozen=True)
class ClassVariants:
    table: dict[str, dict[str, dict[str, Choice]]]
    sheets: tuple[StudentSheet, ...]
    symbolic: tuple[Solution, ...] = ()     # each exercise's own solution, solved once


def class_variants(paths: Iterable[str | Path], roster: list[Student], seed: str, *,
                   cache: bool = True, progress: Callable[[int, int], None] | None = None) -> ClassVariants:
    from robodyn.solvers.exercise.loader import exercise_files, load_exercise
    from robodyn.solvers.solution_cache import cached_solve
    solved = []
    seen: dict[str, Path] = {}
    for path in exercise_files(paths, hint="robodyn sheets takes exercise files or folders"):
        exercise = load_exercise(path)
        if exercise.id in seen:
            raise ExerciseError("id", f"the exercise id {exercise.id!r} is also used by {seen[exercise.id]}",
                                file=str(path), hint="each exercise needs its own id")
        seen[exercise.id] = path
        solved.append((exercise, cached_solve(exercise, cache=cache)))
    if not solved:
        raise ExerciseError(None, "no exercise files found", hint="give exercise .yaml files or folders")
    table: dict[str, dict[str, dict[str, Choice]]] = {}
    tasks, places = [], []
    for student in roster:
        table[student.id] = {}
        for index, (exercise, _) in enumerate(solved):
            if exercise.variants is not None:
                drawn = draw_values(exercise.variants, seed, exercise.id, student.id,
                                    exercise.symbols, base_subs(exercise.problem))
                table[student.id][exercise.id] = drawn
                tasks.append((index, drawn))
                places.append((student.id, index))
    solutions = dict(zip(places, student_solutions(solved, tasks, progress=progress)))
    sheets = tuple(StudentSheet(student, tuple(solutions.get((student.id, index), solution)
                                               for index, (_, solution) in enumerate(solved)))
                   for student in roster)
    return ClassVariants(table, sheets, tuple(solution for _, solution in solved))
