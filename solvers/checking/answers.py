"""Answer files -> records of what each student wrote, located by file and line.

In: paths to answer files (see docs/answers.md): YAML files, one per student
(``student: {id, name}`` and ``answers: {exercise: {item: text}}``), or class CSV files with
the columns ``student_id, student_name, exercise, item, answer``; folders are searched for
both. Out: :class:`StudentAnswers` records (every answer a string, with its line) and
:class:`FileError` records for what cannot be read. Nothing here parses an answer: a
formula stays text until :mod:`robodyn.solvers.checking.check` reads it with the safe parser.

A YAML number counts as its text (``0.150`` stays ``"0.150"``, not the float 0.15); a
duplicate key, bytes that are not UTF-8 or a missing column make the file (for a CSV row
problem: that student) an error, never silently dropped. ``.nan`` and ``.inf`` are no
answers (that item is invalid).

Hostile files are that file's error, never the batch's: an answer file is a regular file of
at most :data:`MAX_ANSWER_BYTES` (a FIFO or a device is refused without being opened for
long), a control character (other than tab and line breaks) rejects the file (in a CSV:
that row), a CSV cell longer than :data:`MAX_CELL_CHARS` makes that row's answer invalid,
reading one file takes at most :data:`READ_SECONDS`, and any other exception while reading
becomes the file's error.
"""

from __future__ import annotations

import csv
import io
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import yaml

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.files import find_files
from robodyn.solvers.exercise.yaml_source import read_bytes, read_yaml_text
from robodyn.solvers.time_limit import time_limit

__all__ = ["AnswerItem", "StudentAnswers", "FileError", "read_answers", "failure_reason",
           "answer_files", "is_answer_data", "CSV_COLUMNS", "MAX_ANSWER_BYTES", "MAX_CELL_CHARS",
           "READ_SECONDS"]

CSV_COLUMNS = ("student_id", "student_name", "exercise", "item", "answer")
MAX_ANSWER_BYTES = 5 * 2 ** 20    # one answer file (YAML or a whole class CSV)
MAX_CELL_CHARS = 131072           # one CSV cell (the csv module's default field limit)
READ_SECONDS = 10                 # reading one answer file (not grading it)
_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f]")
_YAML_SUFFIXES = (".yaml", ".yml")


@dataclass(frozen=True)
class AnswerItem:
    """One answer as written. ``problem`` is set when the answer is not a text at all."""

    exercise: str
    item: str
    answer: str
    line: int | None = None
    problem: str | None = None


@dataclass(frozen=True)
class StudentAnswers:
    id: str
    name: str
    source: str
    items: tuple[AnswerItem, ...]


@dataclass(frozen=True)
class FileError:
    """A file (or part of it) that could not be read; the rest of the batch goes on."""

    file: str
    line: int | None
    message: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}: {self.message}" if self.line else f"{self.file}: {self.message}"


def is_answer_data(data: object) -> bool:
    """An answer file's top level is a mapping with ``student`` (exercise files have ``kind``)."""
    return isinstance(data, dict) and "student" in data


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


def read_answers(path: str | Path) -> tuple[list[StudentAnswers], list[FileError]]:
    """Read one answer file (YAML or CSV, chosen by suffix); never raises for bad content."""
    path = Path(path)
    name = str(path)
    try:
        with time_limit(READ_SECONDS):
            return _read_answers(path, name)
    except Exception as error:  # noqa: BLE001 - whatever a file does, it is that file's error
        return [], [FileError(name, None, f"cannot be read: {failure_reason(error)}")]
    # here only when the limit cut the reading short
    return [], [FileError(name, None, f"cannot be read: it takes more than {READ_SECONDS} s "
                                      "(aliases that expand too far?)")]


def _read_answers(path: Path, name: str) -> tuple[list[StudentAnswers], list[FileError]]:
    try:
        raw = read_bytes(path, MAX_ANSWER_BYTES)
    except ExerciseError as error:
        return [], [FileError(name, None, _message(error))]
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = raw[: error.start].count(b"\n") + 1
        return [], [FileError(name, line, f"byte 0x{raw[error.start]:02x} is not UTF-8 "
                                          "(save the file as UTF-8)")]
    if path.suffix.lower() == ".csv":
        return _read_csv(text, name)
    control = _CONTROL.search(text)
    if control:
        return [], [FileError(name, text.count("\n", 0, control.start()) + 1, _control_message(control))]
    try:
        return [_read_yaml(text, name)], []
    except ExerciseError as error:
        return [], [FileError(name, error.line, _message(error))]


def _control_message(match: re.Match) -> str:
    return (f"control character U+{ord(match.group()):04X} (an answer file holds text: "
            "only tabs and line breaks besides printable characters)")


def _message(error: ExerciseError) -> str:
    text = f"{error.key}: {error.message}" if error.key else error.message
    return text + (f" (hint: {error.hint})" if error.hint else "")


# --------------------------------------------------------------------------- YAML

def _read_yaml(text: str, name: str) -> StudentAnswers:
    data, lines = read_yaml_text(text, name, finite_numbers=False, limit=MAX_ANSWER_BYTES)
    if not is_answer_data(data):
        raise ExerciseError(None, "an answer file is a mapping with 'student' and 'answers'",
                            file=name, line=1, hint="start with 'student: {id: ..., name: ...}'")
    unknown = sorted(str(key) for key in data if key not in ("student", "answers"))
    if unknown:
        key = unknown[0]
        raise ExerciseError(key, "unknown key", file=name, line=lines.get((key,)),
                            hint="an answer file has only 'student' and 'answers'")
    student = data["student"]
    if not isinstance(student, dict) or "id" not in student:
        raise ExerciseError("student", "expected a mapping with 'id' (and 'name')", file=name,
                            line=lines.get(("student",)), hint="student: {id: A0123, name: Ana}")
    for key in student:
        if key not in ("id", "name"):
            raise ExerciseError(f"student.{key}", "unknown key", file=name,
                                line=lines.get(("student", key)), hint="a student has id and name")
    answers = data.get("answers")
    if not isinstance(answers, dict):
        raise ExerciseError("answers", "expected a mapping exercise -> {item: answer}", file=name,
                            line=lines.get(("answers",), lines.get((), 1)),
                            hint="answers: {u05-e10: {tau.1: '...'}}")
    # the source text of non-string scalars (numbers) needs a second, compose-only pass
    plain = all(isinstance(v, str) for entries in answers.values() if isinstance(entries, dict)
                for v in entries.values())
    scalars = {} if plain else _scalar_texts(text)
    items: list[AnswerItem] = []
    for exercise, entries in answers.items():
        exercise_line = lines.get(("answers", exercise))
        if not isinstance(entries, dict):
            raise ExerciseError(f"answers.{exercise}", "expected a mapping item -> answer",
                                file=name, line=exercise_line, hint="e.g. {tau.1: '...'}")
        for item, value in entries.items():
            path = ("answers", exercise, item)
            line = lines.get(path)
            answer, problem = _answer_text(value, scalars.get((str(exercise), str(item))))
            items.append(AnswerItem(str(exercise), str(item), answer, line, problem))
    result = StudentAnswers(id=str(student["id"]), name=str(student.get("name") or ""),
                            source=name, items=tuple(items))
    _refuse_control(result, lines, name)
    return result


def _refuse_control(student: StudentAnswers, lines, name: str) -> None:
    """A control character written as a YAML escape (``"\\e[2J"``) is refused like a raw one:
    it would reach terminals, gradebooks and documents."""
    fields = [("student.id", student.id, ("student", "id")), ("student.name", student.name, ("student", "name"))]
    fields += [(f"answers.{i.exercise}.{i.item}", f"{i.exercise}{i.item}{i.answer}", None) for i in student.items]
    for key, text, path in fields:
        control = _CONTROL.search(text)
        if control:
            line = lines.get(path) if path else next((i.line for i in student.items
                                                      if key == f"answers.{i.exercise}.{i.item}"), None)
            raise ExerciseError(key, _control_message(control), file=name, line=line)


def _answer_text(value: object, written: str | None) -> tuple[str, str | None]:
    """The answer as text: a string as is, any other scalar as written in the file."""
    if isinstance(value, str):
        return value, None
    if isinstance(value, (list, dict)):
        return "", "an answer is a text: write it in quotes, e.g. '[[a, 0], [0, b]]'"
    if value is None:
        return "", None
    if isinstance(value, float) and not math.isfinite(value):
        return "", f"{written or value} is not a finite number"
    return (written if written is not None else str(value)), None


def _scalar_texts(text: str) -> dict[tuple[str, str], str]:
    """Source text of the plain scalars under ``answers`` (compose only: nothing is built)."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError:
        return {}
    found: dict[tuple, str] = {}
    answers = _child(root, "answers")
    if not isinstance(answers, yaml.MappingNode):
        return found
    for key_node, entries in answers.value:
        if isinstance(entries, yaml.MappingNode):
            for item_node, value in entries.value:
                if isinstance(value, yaml.ScalarNode) and isinstance(key_node, yaml.ScalarNode) \
                        and isinstance(item_node, yaml.ScalarNode):
                    found[(key_node.value, item_node.value)] = value.value
    return found


def _child(node: yaml.Node | None, key: str) -> yaml.Node | None:
    if not isinstance(node, yaml.MappingNode):
        return None
    for key_node, value in node.value:
        if isinstance(key_node, yaml.ScalarNode) and key_node.value == key:
            return value
    return None


# --------------------------------------------------------------------------- CSV

def _read_csv(text: str, name: str) -> tuple[list[StudentAnswers], list[FileError]]:
    """A class CSV: one row per answer; rows of a student are grouped, in file order.

    A structural problem (no header, missing column) rejects the file; a bad row (wrong
    number of fields, the same item twice) rejects its student; a row the csv module cannot
    split, with an empty id, a control character or an overlong id, exercise or item is
    skipped with its error; an overlong answer is that item's problem.
    """
    csv.field_size_limit(max(csv.field_size_limit(), MAX_ANSWER_BYTES + 1))
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        header = next(reader, None)
    except csv.Error as error:
        return [], [FileError(name, reader.line_num, f"CSV error: {error}")]
    if header is None:
        return [], [FileError(name, 1, "the file is empty (expected a header: "
                                       + ", ".join(CSV_COLUMNS) + ")")]
    columns = [column.strip().lower() for column in header]
    missing = [column for column in CSV_COLUMNS if column not in columns]
    if missing:
        return [], [FileError(name, 1, f"missing column{'s' if len(missing) > 1 else ''} "
                                       f"{', '.join(missing)} (the header needs "
                                       f"{', '.join(CSV_COLUMNS)})")]
    index = {column: columns.index(column) for column in CSV_COLUMNS}
    students: dict[str, dict] = {}
    errors: list[FileError] = []
    while True:
        before = reader.line_num
        try:
            row = next(reader)
        except StopIteration:
            break
        except csv.Error as error:
            errors.append(FileError(name, reader.line_num, f"CSV error: {error}"))
            if reader.line_num == before:   # no progress: the rest cannot be split
                break
            continue
        try:
            problem = _add_row(row, reader.line_num, columns, index, students)
        except Exception as error:  # noqa: BLE001 - one row's failure is that row's
            problem = f"cannot be read: {failure_reason(error)}"
        if problem:
            errors.append(FileError(name, reader.line_num, problem))
    result = [StudentAnswers(student_id, record["name"], name, tuple(record["items"]))
              for student_id, record in students.items() if record["bad"] is None]
    return result, errors


def _add_row(row: list[str], line: int, columns: list[str], index: dict[str, int],
             students: dict[str, dict]) -> str | None:
    """Add one CSV row to its student; returns the row's error, if any."""
    if not any(cell.strip() for cell in row):
        return None
    if len(row) != len(columns):
        _reject(students, row[index["student_id"]].strip() if len(row) > index["student_id"] else "", line)
        return f"expected {len(columns)} fields, found {len(row)}"
    for cell in row:
        control = _CONTROL.search(cell)
        if control:
            return _control_message(control)
    cell = {column: row[position] for column, position in index.items()}
    for column in ("student_id", "student_name", "exercise", "item"):
        if len(cell[column]) > MAX_CELL_CHARS:
            return f"the {column} cell is longer than {MAX_CELL_CHARS} characters"
    student_id = cell["student_id"].strip()
    if not student_id:
        return "empty student_id"
    record = students.setdefault(student_id, {"name": cell["student_name"].strip(),
                                              "items": [], "seen": {}, "bad": None})
    key = (cell["exercise"].strip(), cell["item"].strip())
    if key in record["seen"]:
        record["bad"] = line
        return (f"duplicate key: student {student_id} answers {key[0]} {key[1]} again "
                f"(first on line {record['seen'][key]}); keep one row")
    record["seen"][key] = line
    answer, problem = cell["answer"], None
    if len(answer) > MAX_CELL_CHARS:
        answer, problem = "", f"the answer is longer than {MAX_CELL_CHARS} characters"
    record["items"].append(AnswerItem(key[0], key[1], answer, line, problem))
    return None


def _reject(students: dict[str, dict], student_id: str, line: int) -> None:
    if student_id:
        students.setdefault(student_id, {"name": "", "items": [], "seen": {}, "bad": None})["bad"] = line
