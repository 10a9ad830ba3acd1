"""Answer files -> records of what each student wrote, located by file and line.

In: paths to answer files (see docs/answers.md): YAML files, one per student
(``student: {id, name}`` and ``answers: {exercise: {item: text}}``), or class CSV files with
the columns ``student_id, student_name, exercise, item, answer``; folders are searched for
both. Out: :class:`StudentAnswers` records (every answer a string, with its line) and
:class:`FileError` records for what cannot be read. Nothing here parses an answer: a
formula stays text until :mod:`robodyn.solvers.checking.check` reads it with the safe parser.

A YAML number counts as its text (``0.150`` stays ``"0.150"``, not the float 0.15). What
one line does costs that line: a duplicate key, a line with a syntax error, an answer that
is not a text make that answer invalid and the student's other answers are graded
(:mod:`.answers_yaml`, :mod:`.answers_csv`); bytes that are not UTF-8 or a missing CSV
column cost the file. Every problem is a :class:`FileError` with its line.

Hostile files are that file's error, never the batch's: an answer file is a regular file of
at most :data:`MAX_ANSWER_BYTES` (a FIFO or a device is refused without being opened for
long), a control character (other than tab and line breaks) rejects the file (in a CSV:
that row), a CSV cell longer than :data:`MAX_CELL_CHARS` makes that row's answer invalid,
reading one file takes at most :data:`READ_SECONDS`, and any other exception while reading
becomes the file's error.
"""


from __future__ import annotations

from pathlib import Path
from typing import Iterable

from robodyn.solvers.checking.answer_records import (
    CONTROL, AnswerItem, FileError, StudentAnswers, control_message, error_message, is_answer_data,
)
from robodyn.solvers.checking.answers_csv import CSV_COLUMNS, read_csv_answers
from robodyn.solvers.checking.answers_yaml import read_yaml_answers
from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.files import find_files
from robodyn.solvers.exercise.yaml_source import read_bytes
from robodyn.solvers.time_limit import time_limit

__all__ = ["AnswerItem", "StudentAnswers", "FileError", "read_answers", "failure_reason",
           "answer_files", "is_answer_data", "CSV_COLUMNS", "MAX_ANSWER_BYTES", "MAX_CELL_CHARS",
           "READ_SECONDS"]

MAX_ANSWER_BYTES = 5 * 2 ** 20    # one answer file (YAML or a whole class CSV)
MAX_CELL_CHARS = 131072           # one CSV cell (the csv module's default field limit)
READ_SECONDS = 10                 # reading one answer file (not grading it)
_YAML_SUFFIXES = (".yaml", ".yml")


def answer_files(paths: Iterable[str | Path]) -> list[Path]:
    """Expand folders into their answer files (``*.yaml``, ``*.yml``, ``*.csv``, recursively).

    Files named explicitly are kept whatever their suffix; inside folders, YAML files whose
    top level has no ``student`` (exercise files) are skipped. A missing path raises
    :class:`ExerciseError`.
    """
    def keep(candidate: Path) -> bool:
        return candidate.suffix.lower() == ".csv" or _looks_like_answers(candidate)
    return find_files(paths, suffixes=(".csv", *_YAML_SUFFIXES), recursive=True, keep=keep,
                      hint="give answer files (.yaml, .csv) or folders of them")


def _looks_like_answers(path: Path) -> bool:
    """Cheap scan for a top-level ``student:`` key; unreadable files count (to be reported)."""
    try:   # the one bounded reader: a FIFO or a device is refused without blocking
        text = read_bytes(path, MAX_ANSWER_BYTES).decode("utf-8-sig")
    except (ExerciseError, UnicodeDecodeError):
        return True
    return any(line.startswith("student:") or line.startswith("student :")
               for line in text.splitlines())


def failure_reason(error: BaseException) -> str:
    """A short reason for an unexpected failure (no traceback, no student text)."""
    if isinstance(error, RecursionError):
        return "it is nested too deeply"
    if isinstance(error, MemoryError):
        return "it needs too much memory"
    return f"unexpected {type(error).__name__}"


def read_answers(path: str | Path, columns=None) -> tuple[list[StudentAnswers], list[FileError]]:
    """Read one answer file (YAML or CSV, chosen by suffix); never raises for bad content. A
    CSV is read through ``columns`` (a :class:`~robodyn.solvers.checking.column_map.ColumnMap`)
    when one is given."""
    path = Path(path)
    name = str(path)
    try:
        with time_limit(READ_SECONDS):
            return _read_answers(path, name, columns)
    except Exception as error:  # noqa: BLE001 - whatever a file does, it is that file's error
        return [], [FileError(name, None, f"cannot be read: {failure_reason(error)}")]
    # here only when the limit cut the reading short
    return [], [FileError(name, None, f"cannot be read: it takes more than {READ_SECONDS} s "
                                      "(aliases that expand too far?)")]


def _read_answers(path: Path, name: str, columns) -> tuple[list[StudentAnswers], list[FileError]]:
    try:
        raw = read_bytes(path, MAX_ANSWER_BYTES)
    except ExerciseError as error:
        return [], [FileError(name, None, error_message(error))]
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw[: error.start].count(b"\n") + 1
        return [], [FileError(name, line, f"byte 0x{raw[error.start]:02x} is not UTF-8 "
                                          "(save the file as UTF-8)")]
    if path.suffix.lower() == ".csv" and columns is not None:
        from robodyn.solvers.checking.column_map import read_mapped_csv
        return read_mapped_csv(text, name, columns, MAX_CELL_CHARS, MAX_ANSWER_BYTES, failure_reason)
    if path.suffix.lower() == ".csv":
        return read_csv_answers(text, name, MAX_CELL_CHARS, MAX_ANSWER_BYTES, failure_reason)
    control = CONTROL.search(text)
    if control:
        return [], [FileError(name, text.count("\n", 0, control.start()) + 1, control_message(control))]
    return read_yaml_answers(text, name, MAX_ANSWER_BYTES)
