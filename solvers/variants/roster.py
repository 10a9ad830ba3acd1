"""The class list: a CSV file ``student_id,name[,email]`` (UTF-8, a BOM allowed, a header row).

In: the path. Out: :class:`Student` records in the file's order. Every problem is an
ExerciseError located by file and line: a missing or unknown column, an empty id or name, a
duplicate id (ids are compared ignoring case, as file systems may), and an id that is not a
safe file name (each student's sheet is ``<student_id>.pdf``): letters, digits, ``-``, ``_``
and ``.`` only, starting with a letter or digit, at most 64 characters, and not a name the
sheets folder already uses (``key``, ``variants``) or one Windows reserves (``con``, ``nul``...).

>>> safe_student_id("A0123"), safe_student_id("../etc/passwd"), safe_student_id("key")
(True, False, False)
"""

from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass
from pathlib import Path

from robodyn.solvers.errors import ExerciseError

__all__ = ["Student", "read_roster", "safe_student_id", "RESERVED_IDS"]

_SAFE = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}")
RESERVED_IDS = frozenset({"key", "variants", "con", "prn", "aux", "nul",
                          *(f"com{i}" for i in range(10)), *(f"lpt{i}" for i in range(10))})
_COLUMNS = ("student_id", "name", "email")
MAX_ROSTER_BYTES = 10 << 20


@dataclass(frozen=True)
class Student:
    id: str
    name: str
    email: str = ""
    line: int | None = None


def safe_student_id(text: str) -> bool:
    """Whether ``text`` may name a file in the sheets folder (see the module's rules)."""
    return bool(_SAFE.fullmatch(text)) and not text.endswith(".") \
        and text.split(".")[0].casefold() not in RESERVED_IDS


def read_roster(path: str | Path) -> list[Student]:
    name = str(path)

    def error(line, message, hint=None):
        return ExerciseError(None, message, file=name, line=line, hint=hint)

    try:
        data = Path(path).read_bytes()
    except OSError as failure:
        raise error(None, f"cannot read the roster: {failure.strerror or failure}") from None
    if len(data) > MAX_ROSTER_BYTES:
        raise error(None, f"the roster is larger than {MAX_ROSTER_BYTES >> 20} MiB")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as failure:
        line = data[:failure.start].count(b"\n") + 1
        raise error(line, "the roster is not UTF-8", hint="save it as UTF-8 (CSV UTF-8)") from None
    rows = csv.reader(io.StringIO(text, newline=""))
    header = next(rows, None)
    if not header:
        raise error(1, "the roster is empty", hint="start with the header student_id,name[,email]")
    columns = [c.strip().casefold() for c in header]
    for column in columns:
        if column not in _COLUMNS:
            raise error(1, f"unknown column {column!r}", hint="the columns are student_id, name and optionally email")
    for column in _COLUMNS[:2]:
        if column not in columns:
            raise error(1, f"missing column {column!r}", hint="the header is student_id,name[,email]")
    if len(set(columns)) != len(columns):
        raise error(1, "a column is named twice in the header")
    students, seen = [], {}
    for row in rows:
        line = rows.line_num
        if not any(cell.strip() for cell in row):
            continue
        if len(row) != len(columns):
            raise error(line, f"expected {len(columns)} fields ({', '.join(columns)}), got {len(row)}",
                        hint="quote a name that holds a comma: \"López, Ana\"")
        cells = {column: cell.strip() for column, cell in zip(columns, row)}
        student_id, student_name = cells["student_id"], cells["name"]
        if not student_id:
            raise error(line, "empty student_id")
        if not safe_student_id(student_id):
            raise error(line, f"student_id {student_id!r} is not a safe file name",
                        hint="use letters, digits, '-', '_' and '.', starting with a letter or digit "
                             "(at most 64), and not key, variants or a reserved device name")
        if not student_name:
            raise error(line, f"empty name for {student_id}")
        folded = student_id.casefold()
        if folded in seen:
            raise error(line, f"student_id {student_id!r} is also on line {seen[folded]}",
                        hint="each student needs an id of their own (ids are compared ignoring case)")
        seen[folded] = line
        students.append(Student(student_id, student_name, cells.get("email", ""), line))
    if not students:
        raise error(1, "the roster lists no students")
    return students
