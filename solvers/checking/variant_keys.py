"""Answer keys per student: each exercise with variants solved ONCE symbolically, then its
key evaluated at every student's numbers (``check --variants``).

In: the exercise files (``--key``) and a ``variants.json`` (written by ``robodyn sheets``).
Out: :class:`VariantKeys`: the shared keys (as :func:`~.keys.load_keys` gives them) and, per
student of the file, ``{exercise id: AnswerKey}``: the exercises without variants share their
key; one with variants gets the key of the student's exercise
(:func:`~robodyn.solvers.variants.apply.apply_variant`), whose solution reuses the symbolic
one (:func:`~robodyn.solvers.variants.solution.variant_solution`: the numbers are recomputed,
nothing is solved again, :mod:`robodyn.solvers.variants.student_numbers`). A student's entry that misses an exercise with variants, or whose
parameters are not the exercise's, is an ExerciseError naming the file and the key.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Mapping

from robodyn.solvers.checking.keys import AnswerKey, build_key, key_files
from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.model import Exercise
from robodyn.solvers.steps import Solution

__all__ = ["VariantKeys", "load_variant_keys", "student_keys"]


@dataclass(frozen=True)
class VariantKeys:
    keys: dict[str, AnswerKey]                        # the shared keys, by exercise id
    students: dict[str, dict[str, AnswerKey]]         # student id -> exercise id -> key


def load_variant_keys(paths: Iterable[str | Path], variants_path: str | Path,
                      cache: bool = True) -> VariantKeys:
    """Load and solve every exercise once, then build every student's keys."""
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.solution_cache import cached_solve
    from robodyn.solvers.variants.variants_file import read_variants_file
    solved: dict[str, tuple[Exercise, Solution]] = {}
    sources: dict[str, Path] = {}
    for path in key_files(paths):
        exercise = load_exercise(path)
        if exercise.id in solved:
            raise ExerciseError("id", f"the exercise id {exercise.id!r} is also used by "
                                      f"{sources[exercise.id]}", file=str(path),
                                hint="each key needs its own id")
        solved[exercise.id] = exercise, cached_solve(exercise, cache=cache)
        sources[exercise.id] = path
    table = read_variants_file(variants_path)
    keys = {exercise_id: build_key(exercise, solution) for exercise_id, (exercise, solution) in solved.items()}
    return VariantKeys(keys, student_keys(solved, keys, table, str(variants_path)))


def student_keys(solved: Mapping[str, tuple[Exercise, Solution]], keys: Mapping[str, AnswerKey],
                 table: Mapping, source: str) -> dict[str, dict[str, AnswerKey]]:
    """``{student: {exercise id: key}}`` for every student of ``table`` (variants.json read)."""
    from robodyn.solvers.variants.student_numbers import student_solutions
    exercises = list(solved.values())
    tasks, places = [], []
    for student, drawn_by_exercise in table.items():
        for index, (exercise, _) in enumerate(exercises):
            spec = exercise.variants
            if spec is None:
                continue
            drawn = drawn_by_exercise.get(exercise.id)
            where = f"{student}.{exercise.id}"
            if drawn is None:
                raise ExerciseError(student, f"no numbers for exercise {exercise.id}", file=source,
                                    hint="write variants.json with robodyn sheets for the same exercises")
            if set(drawn) != set(spec.names):
                raise ExerciseError(where, f"expected the parameters {', '.join(spec.names)}, got "
                                           f"{', '.join(drawn) or 'none'}", file=source)
            for name in spec.names:
                expected = spec.parameter(name).choices[0].dimension
                if drawn[name].dimension != expected:
                    raise ExerciseError(f"{where}.{name}", f"{drawn[name].text} is not in a unit of the "
                                                           "kind the exercise varies", file=source)
            tasks.append((index, drawn))
            places.append((student, exercise.id))
    found: dict[str, dict[str, AnswerKey]] = {student: dict(keys) for student in table}
    for (student, exercise_id), key in zip(places, student_solutions(exercises, tasks, keys=True)):
        found[student][exercise_id] = key
    return found
