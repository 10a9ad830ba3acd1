"""A class CSV of answers -> one :class:`StudentAnswers` per student, and the file's errors.

Columns ``student_id, student_name, exercise, item, answer`` (any order, header first), and
optionally ``email`` (the student's first non-empty one is kept);
rows of one student are grouped in file order (docs/answers.md#csv-one-file-per-class). A
structural problem (no header, a missing column, quoting the csv module cannot split)
costs the file or the rows it cannot split; a bad row costs that answer only:

- the same exercise and item twice: that item is ``invalid`` with both lines;
- a wrong number of fields: that item is ``invalid`` when its student, exercise and item
  can be read, else the row is skipped;
- an empty ``student_id``, a control character or an overlong id, name, exercise or item
  cell: the row is skipped with its error; an overlong answer is that item's problem.
"""

from __future__ import annotations

import csv
import io

from robodyn.solvers.checking.answer_records import CONTROL, AnswerItem, FileError, StudentAnswers, control_message

__all__ = ["read_csv_answers", "opened_csv", "csv_rows", "add_row", "grouped_items", "CSV_COLUMNS"]

CSV_COLUMNS = ("student_id", "student_name", "exercise", "item", "answer")


def opened_csv(text: str, name: str, file_bytes: int, expected: str):
    """(reader, header, None) of a decoded CSV, or (None, None, the FileError) when its
    header cannot be read or it is empty (``expected`` says what the header should be)."""
    csv.field_size_limit(max(csv.field_size_limit(), file_bytes + 1))
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        header = next(reader, None)
    except csv.Error as error:
        return None, None, FileError(name, reader.line_num, f"CSV error: {error}")
    if header is None:
        return None, None, FileError(name, 1, f"the file is empty (expected {expected})")
    return reader, header, None


def read_csv_answers(text: str, name: str, cell_chars: int, file_bytes: int,
                     failure_reason) -> tuple[list[StudentAnswers], list[FileError]]:
    """Read a class CSV already decoded; never raises for bad content."""
    reader, header, error = opened_csv(text, name, file_bytes,
                                       "a header: " + ", ".join(CSV_COLUMNS))
    if error is not None:
        return [], [error]
    columns = [column.strip().lower() for column in header]
    missing = [column for column in CSV_COLUMNS if column not in columns]
    if missing:
        return [], [FileError(name, 1, f"missing column{'s' if len(missing) > 1 else ''} "
                                       f"{', '.join(missing)} (the header needs "
                                       f"{', '.join(CSV_COLUMNS)})")]
    index = {column: columns.index(column) for column in CSV_COLUMNS}
    email_at = columns.index("email") if "email" in columns else None
    students: dict[str, dict] = {}
    errors: list[FileError] = []
    for row in csv_rows(reader, name, errors):
        try:
            problem = add_row(row, reader.line_num, columns, index, students, cell_chars)
        except Exception as error:  # noqa: BLE001 - one row's failure is that row's
            problem = f"cannot be read: {failure_reason(error)}"
        if problem:
            errors.append(FileError(name, reader.line_num, problem))
        _keep_email(row, email_at, index, students, cell_chars)
    result = [StudentAnswers(student_id, record["name"], name, tuple(grouped_items(record)),
                             email=record.get("email", ""))
              for student_id, record in students.items()]
    return result, errors


def csv_rows(reader, name: str, errors: list[FileError]):
    """The rows of ``reader`` (a csv.reader); a row the csv module cannot split is a
    FileError in ``errors`` at its line, and reading goes on (unless it cannot move on)."""
    while True:
        before = reader.line_num
        try:
            yield next(reader)
        except StopIteration:
            return
        except csv.Error as error:
            errors.append(FileError(name, reader.line_num, f"CSV error: {error}"))
            if reader.line_num == before:   # no progress: the rest cannot be split
                return


def _keep_email(row: list[str], at: int | None, index: dict[str, int], students: dict[str, dict],
                cell_chars: int) -> None:
    """The row's ``email`` cell, for its student, when the file has that column and the
    student has none yet (a control character or an overlong cell skipped the row already)."""
    if at is None or at >= len(row) or index["student_id"] >= len(row):
        return
    record = students.get(row[index["student_id"]].strip())
    email = row[at].strip()
    if record is not None and email and len(email) <= cell_chars and not CONTROL.search(email):
        record.setdefault("email", email)


def grouped_items(record: dict) -> list[AnswerItem]:
    """A student's answers; an item given on several rows is invalid, naming them all."""
    items = []
    for item in record["items"]:
        rows = record["seen"][(item.exercise, item.item)]
        if len(rows) > 1:
            where = " and ".join(map(str, rows))
            item = AnswerItem(item.exercise, item.item, item.answer, rows[0],
                              f"answered more than once (lines {where}): keep one row", "duplicate",
                              tuple(rows))
        items.append(item)
    return items


def add_row(row: list[str], line: int, columns: list[str], index: dict[str, int],
            students: dict[str, dict], cell_chars: int, wrong_fields: str | None = None) -> str | None:
    """Add one CSV row to its student; returns the row's error, if any. ``wrong_fields`` says
    that the row it comes from has the wrong number of fields (a column map's row)."""
    if not any(cell.strip() for cell in row):
        return None
    for cell in row:
        control = CONTROL.search(cell)
        if control:
            return control_message(control) + "; the row is skipped"
    wrong_count = wrong_fields is not None or len(row) != len(columns)
    cell = {column: (row[position] if position < len(row) else None) for column, position in index.items()}
    for column in ("student_id", "student_name", "exercise", "item"):
        if cell[column] is not None and len(cell[column]) > cell_chars:
            return f"the {column} cell is longer than {cell_chars} characters; the row is skipped"
    student_id = (cell["student_id"] or "").strip()
    if not student_id:
        return "empty student_id; the row is skipped"
    fields = wrong_fields or f"expected {len(columns)} fields, found {len(row)}"
    if wrong_count and (cell["exercise"] is None or cell["item"] is None):
        return fields + "; the row is skipped"
    record = students.setdefault(student_id, {"name": (cell["student_name"] or "").strip(),
                                              "items": [], "seen": {}})
    key = (cell["exercise"].strip(), cell["item"].strip())
    seen = record["seen"].setdefault(key, [])
    seen.append(line)
    if len(seen) > 1:
        return (f"duplicate key: student {student_id} answers {key[0]} {key[1]} again "
                f"(first on line {seen[0]}); neither row is graded, keep one")
    answer, problem = cell["answer"] or "", None
    if wrong_count:
        answer, problem = "", fields + " (quote an answer that holds commas)"
    elif len(answer) > cell_chars:
        answer, problem = "", f"the answer is longer than {cell_chars} characters"
    record["items"].append(AnswerItem(key[0], key[1], answer, line, problem))
    return f"{key[0]} {key[1]}: {problem}" if problem else None
