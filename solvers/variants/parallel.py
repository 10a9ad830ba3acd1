"""Every student's numbers for every exercise, over the machine's processors.

In: the solved exercises (each with its symbolic solution, solved once) and the tasks
``(exercise index, drawn values)``. Out: per task, either the student's numbers
(:func:`~.solution.variant_numbers`, put into the symbolic solution here) or their answer key
(``keys=True``). Forked workers inherit the solved exercises (nothing is pickled on the way
in); only the small results come back. One process, or fewer than ``SERIAL_BELOW`` tasks,
runs in this process.
"""

from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor
from typing import Callable, Sequence

from robodyn.solvers.variants.apply import apply_variant
from robodyn.solvers.variants.solution import variant_numbers, with_numbers

__all__ = ["student_solutions", "SERIAL_BELOW"]

SERIAL_BELOW = 16
_solved: Sequence = ()


def _init(solved, forked: bool = False) -> None:
    global _solved
    if forked:   # the command's time limit is the parent's to enforce (as in checking.batch)
        from robodyn.solvers.time_limit import forget_inherited_limits
        forget_inherited_limits()
    _solved = solved


def _numbers(task):
    index, drawn = task
    exercise, symbolic = _solved[index]
    return variant_numbers(symbolic, apply_variant(exercise, drawn))


def _key(task):
    from robodyn.solvers.checking.keys import build_key
    index, drawn = task
    exercise, symbolic = _solved[index]
    variant = apply_variant(exercise, drawn)
    return build_key(variant, with_numbers(symbolic, variant, variant_numbers(symbolic, variant)))


def student_solutions(solved: Sequence, tasks: Sequence[tuple[int, dict]], *, keys: bool = False,
                      jobs: int | None = None, progress: Callable[[int, int], None] | None = None) -> list:
    """The solution (or, with ``keys``, the answer key) of each task, in order."""
    jobs = max(1, min(jobs or os.cpu_count() or 1, os.cpu_count() or 1))
    work = _key if keys else _numbers
    results = []
    if jobs == 1 or len(tasks) < SERIAL_BELOW:
        _init(solved)
        for done, task in enumerate(tasks, start=1):
            results.append(work(task))
            if progress:
                progress(done, len(tasks))
    else:
        import multiprocessing
        context = multiprocessing.get_context("fork") if "fork" in multiprocessing.get_all_start_methods() else None
        with ProcessPoolExecutor(max_workers=jobs, mp_context=context, initializer=_init,
                                 initargs=(solved, True)) as pool:
            chunk = max(1, len(tasks) // (jobs * 8))
            for done, result in enumerate(pool.map(work, tasks, chunksize=chunk), start=1):
                results.append(result)
                if progress:
                    progress(done, len(tasks))
    if keys:
        return results
    return [with_numbers(solved[index][1], apply_variant(solved[index][0], drawn), numbers)
            for (index, drawn), numbers in zip(tasks, results)]
