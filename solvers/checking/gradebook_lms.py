"""A check report -> the grade import CSV of a learning platform: Moodle's or Canvas's.

Both have one row per student and one column per exercise (the sum of the scores of its
graded items; 0 when the student answered none of it), then a total. Only the identifying
columns differ (docs/answers.md#lms-gradebooks):

- **moodle** (Grades > Import > CSV file): ``ID number, Email address, Full name``, the
  exercises, ``Total``. At import the teacher maps ``ID number`` (the student id) to the
  user field "ID number", or ``Email address`` to "Email address", and each exercise column
  to a grade item.
- **canvas** (Grades > Import): ``Student, ID, SIS User ID, SIS Login ID, Section``, the
  exercises, ``Final Points``; the second row is ``Points Possible`` with each exercise's
  points. ``SIS User ID`` is the student id, ``SIS Login ID`` the email (the student id when
  there is none), ``ID`` (Canvas's own user number) and ``Section`` are left empty.
  ``Final Points`` is a column Canvas exports and ignores on import.

An exercise's points possible are the most points any student's graded items of it are
worth. Cells are neutralised for spreadsheets as the item gradebook's are.
"""

from __future__ import annotations

from typing import Any

from robodyn.solvers.checking.report import neutralised, score_number
from robodyn.solvers.checking.results import CheckReport, StudentResult

__all__ = ["LMS_FORMATS", "MOODLE_COLUMNS", "CANVAS_COLUMNS", "lms_rows", "exercise_columns"]

MOODLE_COLUMNS = ("ID number", "Email address", "Full name")
CANVAS_COLUMNS = ("Student", "ID", "SIS User ID", "SIS Login ID", "Section")
CANVAS_POINTS_ROW = "    Points Possible"   # as Canvas writes it in its own export
LMS_FORMATS = ("moodle", "canvas")


def exercise_columns(report: CheckReport) -> list[str]:
    """Every graded exercise id, in the order it first appears."""
    seen: dict[str, None] = {}
    for student in report.students:
        for item in student.items:
            if item.exercise:
                seen.setdefault(item.exercise, None)
    return list(seen)


def _scores(student: StudentResult, exercises: list[str]) -> list[int | float]:
    totals = dict.fromkeys(exercises, 0.0)
    for item in student.items:
        if item.exercise in totals:
            totals[item.exercise] += item.score
    return [score_number(totals[exercise]) for exercise in exercises]


def _possible(report: CheckReport, exercises: list[str]) -> list[int | float]:
    most = dict.fromkeys(exercises, 0.0)
    for student in report.students:
        worth = dict.fromkeys(exercises, 0.0)
        for item in student.items:
            if item.exercise in worth:
                worth[item.exercise] += item.max_score
        for exercise in exercises:
            most[exercise] = max(most[exercise], worth[exercise])
    return [score_number(most[exercise]) for exercise in exercises]


def lms_rows(report: CheckReport, lms: str) -> list[list[Any]]:
    """The rows (header first) of ``lms``'s grade import file, cells neutralised."""
    exercises = exercise_columns(report)
    if lms == "moodle":
        rows: list[list[Any]] = [[*MOODLE_COLUMNS, *exercises, "Total"]]
        for student in report.students:
            rows.append([student.id, student.email, student.name, *_scores(student, exercises),
                         score_number(student.score)])
    elif lms == "canvas":
        possible = _possible(report, exercises)
        rows = [[*CANVAS_COLUMNS, *exercises, "Final Points"],
                [CANVAS_POINTS_ROW, "", "", "", "", *possible, score_number(sum(possible))]]
        for student in report.students:
            rows.append([student.name or student.id, "", student.id, student.email or student.id, "",
                         *_scores(student, exercises), score_number(student.score)])
    else:
        raise ValueError(f"unknown LMS gradebook format {lms!r}")
    return [[neutralised(cell) for cell in row] for row in rows]
