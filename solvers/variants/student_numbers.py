"""Every student's numbers for every exercise, from each exercise's one symbolic solution.

In: the solved exercises (each with its symbolic solution, solved once) and the tasks
``(exercise index, drawn values)``. Out: per task, the student's solution
(:func:`~.solution.variant_solution`, with each exercise :func:`~.solution.prepare`-d once)
or, with ``keys=True``, their answer key.

It runs in this process: measured on the 2-core machine (bench/bench_sheets.py), a pool of
forked workers was slower than one process (sending the numeric results back, sympy
matrices, costs more than computing them), so there is no pool here.
"""

from __future__ import annotations

from typing import Callable, Sequence

from robodyn.solvers.variants.apply import apply_variant
from robodyn.solvers.variants.solution import prepare, variant_solution

__all__ = ["student_solutions"]


def student_solutions(solved: Sequence, tasks: Sequence[tuple[int, dict]], *, keys: bool = False,
                      progress: Callable[[int, int], None] | None = None) -> list:
    """The solution (or, with ``keys``, the answer key) of each task, in order."""
    from robodyn.solvers.checking.keys import build_key
    prepared: dict[int, dict | None] = {}
    results = []
    for done, (index, drawn) in enumerate(tasks, start=1):
        exercise, symbolic = solved[index]
        if index not in prepared:
            prepared[index] = prepare(symbolic, exercise)
        variant = apply_variant(exercise, drawn)
        solution = variant_solution(symbolic, variant, prepared[index])
        results.append(build_key(variant, solution) if keys else solution)
        if progress:
            progress(done, len(tasks))
    return results
