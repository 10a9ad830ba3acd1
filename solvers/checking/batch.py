"""Many answer files at once: a process pool that survives the death of a worker.

In: answer files (or folders), the keys and the settings. Out: a
:class:`~robodyn.solvers.checking.results.CheckReport` in the order of the files. YAML
files are read by the workers; class CSV files are read here and split by student so one
big class still spreads over the workers.

Nothing one file does stops the batch: any exception while reading or grading a file is
that file's :class:`~robodyn.solvers.checking.answers.FileError`; a worker process that
dies (out of memory, a crash) is replaced: the files it may have been grading are graded
again, each suspect alone in a process first, and one that kills its process alone is
reported. The same
student id in two files is graded once: the first file in path order (the order the
files are given, folders sorted) is graded, each later one is an error naming the file
that was graded. A file (a student of a class CSV) that uses up ``Settings.file_seconds``
has its remaining answers ``invalid`` and the batch goes on. Each file is graded as the stage ``grading <file>`` of the command's
time limit, which always passes through.
"""

from __future__ import annotations

import os
import signal
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

from robodyn.solvers.checking.answers import FileError, StudentAnswers, answer_files, failure_reason, read_answers
from robodyn.solvers.checking import check as checking
from robodyn.solvers.checking.check import check_student
from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.checking.results import CheckReport, Settings, StudentResult
from robodyn.solvers.time_limit import stage

__all__ = ["check_batch"]

Task = Path | StudentAnswers
Outcome = tuple[list[StudentResult], list[FileError]]

_worker_keys: Mapping[str, AnswerKey] = {}
_worker_settings = Settings()
# check --variants: student id -> that student's keys (solvers/checking/variant_keys.py)
_worker_student_keys: Mapping[str, Mapping[str, AnswerKey]] | None = None


def _init_worker(keys: Mapping[str, AnswerKey], settings: Settings, student_keys=None) -> None:
    global _worker_keys, _worker_settings, _worker_student_keys
    _worker_keys, _worker_settings, _worker_student_keys = keys, settings, student_keys


def _init_process(keys: Mapping[str, AnswerKey], settings: Settings, parent: int,
                  student_keys=None) -> None:
    """A forked worker: forget the limits it inherited (the command's limit is the parent's
    to enforce; a copy here would fire in the worker and come back as a foreign exception)."""
    from robodyn.solvers.time_limit import forget_inherited_limits
    _die_with_parent(parent)
    forget_inherited_limits()
    _init_worker(keys, settings, student_keys)


def _die_with_parent(parent: int) -> None:
    """Ask Linux to kill this worker when the checking process ``parent`` dies, even by
    SIGKILL (which runs no clean-up there): no orphan goes on grading. Elsewhere a no-op."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        pr_set_pdeathsig = 1
        libc.prctl(pr_set_pdeathsig, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:   # the parent died before the request took effect
        os._exit(1)


def _source(task: Task) -> str:
    return task.source if isinstance(task, StudentAnswers) else str(task)


def _run_task(task: Task) -> Outcome:
    """One unit of work: an answer file to read and grade, or one student already read."""
    started = checking.monotonic()   # the file's budget (Settings.file_seconds) counts reading too
    try:
        if isinstance(task, StudentAnswers):
            students, errors = [task], []
        else:
            students, errors = read_answers(task)
        results = []
        for student in students:
            keys = _worker_keys
            if _worker_student_keys is not None:
                keys = _worker_student_keys.get(student.id)
                if keys is None:   # an error for this student only
                    errors.append(FileError(student.source, None, f"student {student.id!r} is not in "
                                                                  "the variants file: not graded"))
                    continue
            result, item_errors = check_student(student, keys, _worker_settings, started)
            results.append(result)
            errors += item_errors
        return results, errors
    except Exception as error:  # noqa: BLE001 - this file's failure, never the batch's
        return [], [FileError(_source(task), None, f"cannot be graded: {failure_reason(error)}")]


def _died(task: Task) -> Outcome:
    return [], [FileError(_source(task), None, "the process grading this file died (out of "
                                               "memory?); nothing in it is graded")]


def _pool_round(tasks: Sequence[Task], indices: Sequence[int], outcomes: list, jobs: int,
                keys: Mapping[str, AnswerKey], settings: Settings,
                advance: Callable[[], None]) -> list[int]:
    """Grade ``indices`` in one pool; returns those lost because a worker died."""
    pool = ProcessPoolExecutor(max_workers=min(jobs, len(indices)), initializer=_init_process,
                               initargs=(dict(keys), settings, os.getpid(), _worker_student_keys))
    lost: list[int] = []
    finished = False
    try:
        futures = [(n, pool.submit(_run_task, tasks[n])) for n in indices]
        for n, future in futures:
            with stage(f"grading {_source(tasks[n])}"):
                try:
                    outcomes[n] = future.result()
                except BrokenProcessPool:
                    lost.append(n)
                    continue
                except Exception as error:  # noqa: BLE001 - e.g. a result that cannot be sent back
                    outcomes[n] = [], [FileError(_source(tasks[n]), None,
                                                 f"cannot be graded: {failure_reason(error)}")]
            advance()
        finished = True
    finally:
        if finished:
            pool.shutdown(wait=True)
        else:  # a time limit or an interrupt: do not wait for the workers, stop them
            for process in list(getattr(pool, "_processes", {}).values()):
                process.terminate()
            pool.shutdown(wait=False, cancel_futures=True)
    return lost


def _pooled(tasks: Sequence[Task], keys, settings, jobs: int, advance) -> list[Outcome]:
    """Pool rounds until every task has an outcome. After a round that lost tasks (a worker
    died), the first lost task runs alone -- dying again names it -- and the rest in a new pool."""
    outcomes: list = [None] * len(tasks)
    pending = _pool_round(tasks, range(len(tasks)), outcomes, jobs, keys, settings, advance)
    while pending:
        n, pending = pending[0], pending[1:]
        if _pool_round(tasks, [n], outcomes, 1, keys, settings, advance):
            outcomes[n] = _died(tasks[n])
            advance()
        if pending:
            pending = _pool_round(tasks, pending, outcomes, jobs, keys, settings, advance)
    return outcomes


def _first_file_wins(outcomes: Iterable[Outcome]) -> tuple[list[StudentResult], list[FileError]]:
    students: list[StudentResult] = []
    errors: list[FileError] = []
    graded: dict[str, str] = {}
    for results, task_errors in outcomes:
        for result in results:
            first = graded.get(result.id)
            if first is None:
                graded[result.id] = result.source
                students.append(result)
            else:
                where = "earlier in the same file" if first == result.source else f"also in {first}"
                errors.append(FileError(result.source, None, f"student id {result.id!r} is {where}; "
                                                             f"only the first ({first}) is graded"))
        errors += task_errors
    return students, errors


def check_batch(paths: Iterable[str | Path], keys: Mapping[str, AnswerKey], *, jobs: int | None = None,
                settings: Settings = Settings(),
                progress: Callable[[int, int], None] | None = None, columns=None,
                student_keys: Mapping[str, Mapping[str, AnswerKey]] | None = None) -> CheckReport:
    """Grade answer files (or folders of them) against ``keys``, ``jobs`` processes at once.

    ``student_keys`` (``check --variants``): each student graded against their own keys; a
    student without an entry is an error for that student only.

    Results keep the order of the files; ``progress(done, total)`` is called as tasks finish.
    Class CSVs are read through ``columns`` (a column map) when one is given.
    """
    files = answer_files(paths)
    tasks: list[Task] = []
    errors: list[FileError] = []
    for file in files:
        if file.suffix.lower() == ".csv":
            with stage(f"grading {file}"):
                students, file_errors = read_answers(file, columns)
            tasks += students
            errors += file_errors
        else:
            tasks.append(file)
    cpus = os.cpu_count() or 1
    jobs = max(1, min(jobs or cpus, cpus))   # more processes than CPUs only cost memory
    done = 0
    _init_worker(keys, settings, student_keys)   # the pool's workers get the same

    def advance() -> None:
        nonlocal done
        done += 1
        if progress:
            progress(done, len(tasks))

    if jobs == 1 or len(tasks) < 2:
        outcomes = []
        for task in tasks:
            with stage(f"grading {_source(task)}"):
                outcomes.append(_run_task(task))
            advance()
    else:
        outcomes = _pooled(tasks, keys, settings, jobs, advance)
    students, task_errors = _first_file_wins(outcomes)
    return CheckReport(tuple(students), tuple(errors + task_errors))
