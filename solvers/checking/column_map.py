"""A class answer CSV exported from an LMS quiz, read through a column map (``--columns``).

An LMS export has one row per student and one column per question (Moodle's "Responses"
report: ``Surname, First name, ID number, Email address, ..., Response 1, Response 2``). A
small YAML map says which column is what (docs/answers.md#a-column-map-for-lms-exports):

.. code-block:: yaml

    student_id: ID number
    name: [First name, Surname]        # one column, or several joined with a space
    email: Email address               # optional
    exercise: u05-e09                  # optional: the exercise of items given as a path only
    items:
      Response 1: mass                 # an item path of ``exercise``
      Response 2: {exercise: u05-e10, item: tau.1}

:func:`read_column_map` reads the map (a bounded safe YAML reader; every problem an
:class:`ExerciseError` with the map's file, line and key). :func:`read_mapped_csv` reads one
CSV through it: a mapped column missing from the header costs that file (the message names
the map's line); each row becomes the long rows of :mod:`.answers_csv` (``student_id,
student_name, exercise, item, answer``), so a bad cell costs that item only, exactly as
there. An empty cell, or ``-`` (Moodle's mark for no response), is not an answer.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from robodyn.solvers.checking.answer_records import CONTROL, FileError, StudentAnswers, control_message
from robodyn.solvers.checking.answers_csv import CSV_COLUMNS, add_row, csv_rows, grouped_items, \
    opened_csv
from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.exercise.yaml_source import read_yaml

__all__ = ["ColumnMap", "MappedItem", "read_column_map", "read_mapped_csv", "MAP_KEYS"]

MAP_KEYS = ("student_id", "name", "email", "exercise", "items")
_NO_ANSWER = ("", "-")
_HINT = "e.g. items: {Response 1: {exercise: u05-e09, item: mass}}"


@dataclass(frozen=True)
class MappedItem:
    """One answer column: the exercise and item path it holds, and where the map says so."""

    column: str
    exercise: str
    item: str
    line: int | None


@dataclass(frozen=True)
class ColumnMap:
    file: str
    student_id: str
    name: tuple[str, ...]
    email: str | None
    items: tuple[MappedItem, ...]
    lines: dict            # map key path -> its line, to name it in a CSV's errors

    def columns(self) -> list[tuple[str, str, int | None]]:
        """Every column the map uses: (column, the map key naming it, its line)."""
        used = [(self.student_id, "student_id", self.lines.get(("student_id",)))]
        used += [(column, "name", self.lines.get(("name",))) for column in self.name]
        if self.email is not None:
            used.append((self.email, "email", self.lines.get(("email",))))
        used += [(item.column, f"items.{item.column}", item.line) for item in self.items]
        return used


def read_column_map(path: str | Path) -> ColumnMap:
    """Read and check a column map; raises a located ExerciseError for any problem."""
    name = str(path)
    data, lines = read_yaml(path)
    r = FieldReader(data, lines, name, symbol=lambda text: None)
    if not isinstance(data, dict):
        raise ExerciseError(None, "a column map is a mapping with student_id and items", file=name,
                            line=1, hint="student_id: ID number, then items: {Response 1: ...}")
    r.mapping((), MAP_KEYS, required=("student_id", "items"))
    student_id = _column(r, ("student_id",))
    names: tuple[str, ...] = ()
    if "name" in data:
        value = data["name"]
        if isinstance(value, list):
            if not value:
                raise r.error(("name",), "expected one column or a list of columns, got an empty list")
            names = tuple(_column(r, ("name", n)) for n in range(len(value)))
        else:
            names = (_column(r, ("name",)),)
    email = _column(r, ("email",)) if "email" in data else None
    exercise = _text(r, ("exercise",)) if "exercise" in data else None
    items_value = data["items"]
    if not isinstance(items_value, dict) or not items_value:
        raise r.error(("items",), "expected a mapping CSV column -> item, with at least one column",
                      hint=_HINT)
    items = []
    for column in items_value:
        path = ("items", column)
        _column(r, path, str(column))
        value = items_value[column]
        if isinstance(value, dict):
            r.mapping(path, ("exercise", "item"), required=("item",))
            item_exercise = _text(r, path + ("exercise",)) if "exercise" in value else exercise
            item = _text(r, path + ("item",))
        else:
            item_exercise, item = exercise, _text(r, path)
        if item_exercise is None:
            raise r.error(path, "no exercise for this item: write {exercise: ..., item: ...} "
                                "or give a top-level exercise", hint=_HINT)
        items.append(MappedItem(str(column).strip(), item_exercise, item, r.line(path)))
    used = [student_id, *names, *([email] if email else [])]
    for mapped in items:
        if mapped.column in used:
            raise r.error(("items", mapped.column), f"the column {mapped.column!r} is used twice in the map")
        used.append(mapped.column)
    holder: dict[tuple[str, str], str] = {}
    for mapped in items:
        first = holder.setdefault((mapped.exercise, mapped.item), mapped.column)
        if first != mapped.column:
            raise r.error(("items", mapped.column), f"{mapped.exercise} {mapped.item} is also held by "
                                                    f"the column {first!r}; map each item to one column")
    return ColumnMap(name, student_id, names, email, tuple(items), dict(lines))


def _text(r: FieldReader, path: tuple) -> str:
    text = r.string(path).strip()
    if not text:
        raise r.error(path, "expected a text, got an empty one")
    return text


def _column(r: FieldReader, path: tuple, given: str | None = None) -> str:
    """A column name of the CSV header (a non-empty text without control characters)."""
    text = (given if given is not None else r.string(path)).strip()
    if not text or CONTROL.search(text):
        raise r.error(path, "expected the name of a column of the CSV header")
    return text


def _header_index(header: list[str]) -> dict[str, int]:
    index: dict[str, int] = {}
    for position, column in enumerate(header):
        index.setdefault(column.strip().casefold(), position)
    return index


def read_mapped_csv(text: str, name: str, column_map: ColumnMap, cell_chars: int, file_bytes: int,
                    failure_reason) -> tuple[list[StudentAnswers], list[FileError]]:
    """Read an LMS answer CSV already decoded, through ``column_map``; never raises for bad content."""
    reader, header, error = opened_csv(text, name, file_bytes,
                                       f"a header with the columns of {column_map.file}")
    if error is not None:
        return [], [error]
    index = _header_index(header)
    missing = [f"{column!r} ({column_map.file}:{line}: {key})" for column, key, line in column_map.columns()
               if column.casefold() not in index]
    if missing:
        return [], [FileError(name, 1, f"the header has no column {', '.join(missing)}; "
                                       f"the header has: {', '.join(h.strip() for h in header)}")]
    students: dict[str, dict] = {}
    emails: dict[str, str] = {}
    errors: list[FileError] = []
    long_index = {column: n for n, column in enumerate(CSV_COLUMNS)}
    for row in csv_rows(reader, name, errors):
        try:
            errors += _add_mapped_row(row, reader.line_num, len(header), index, column_map, students,
                                      emails, long_index, cell_chars, name)
        except Exception as error:  # noqa: BLE001 - one row's failure is that row's
            errors.append(FileError(name, reader.line_num, f"cannot be read: {failure_reason(error)}"))
    result = [StudentAnswers(student_id, record["name"], name, tuple(grouped_items(record)),
                             email=emails.get(student_id, ""))
              for student_id, record in students.items()]
    return result, errors


def _add_mapped_row(row: list[str], line: int, width: int, index: dict[str, int], column_map: ColumnMap,
                    students: dict, emails: dict, long_index: dict, cell_chars: int,
                    name: str) -> list[FileError]:
    """One student's row -> their long rows; returns the row's errors."""
    if not any(cell.strip() for cell in row):
        return []
    for cell in row:
        control = CONTROL.search(cell)
        if control:
            return [FileError(name, line, control_message(control) + "; the row is skipped")]

    def cell(column: str) -> str | None:
        position = index[column.casefold()]
        return row[position] if position < len(row) else None

    student_id = (cell(column_map.student_id) or "").strip()
    if not student_id:
        return [FileError(name, line, f"empty {column_map.student_id!r} (the student id); the row is skipped")]
    full_name = " ".join(part.strip() for part in map(cell, column_map.name) if part and part.strip())
    if len(student_id) > cell_chars or len(full_name) > cell_chars:
        return [FileError(name, line, f"the student id or name is longer than {cell_chars} characters; "
                                      "the row is skipped")]
    # a student who answered nothing is still listed (the gradebook has everyone)
    students.setdefault(student_id, {"name": full_name, "items": [], "seen": {}})
    if column_map.email is not None and (cell(column_map.email) or "").strip():
        emails.setdefault(student_id, cell(column_map.email).strip())
    errors = []
    short = len(row) != width
    for mapped in column_map.items:
        answer = cell(mapped.column)
        if not short and (answer or "").strip() in _NO_ANSWER:
            continue
        long_row = [student_id, full_name, mapped.exercise, mapped.item, answer or ""]
        if short:   # the item stays, invalid, as a long CSV row with the wrong field count does
            long_row[long_index["answer"]] = ""
        problem = add_row(long_row, line, list(CSV_COLUMNS), long_index, students, cell_chars,
                          wrong_fields=f"expected {width} fields, found {len(row)}" if short else None)
        if problem:
            errors.append(FileError(name, line, f"{mapped.column}: {problem}"))
    return errors
