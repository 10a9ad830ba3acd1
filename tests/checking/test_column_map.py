"""``--columns map.yaml``: an LMS quiz export (one row per student, one column per question)
read through a column map; located errors for the map, a bad cell costs that item only."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from robodyn.solvers.checking.answers import MAX_ANSWER_BYTES, MAX_CELL_CHARS, failure_reason, read_answers
from robodyn.solvers.checking.column_map import read_column_map, read_mapped_csv
from robodyn.solvers.errors import ExerciseError
from tests.support.processes import run_robodyn

ROOT = Path(__file__).resolve().parents[2]
LMS = ROOT / "tests" / "data" / "answers" / "lms"
EXERCISES = ROOT / "exercises" / "unidad05"
MAP = """student_id: ID number
name: [First name, Surname]
email: Email address
exercise: u05-e09
items:
  Response 1: mass
  Response 2: {exercise: u05-e10, item: tau.1}
"""
HEADER = "Surname,First name,ID number,Email address,Response 1,Response 2\n"


@pytest.fixture
def column_map(tmp_path):
    path = tmp_path / "map.yaml"
    path.write_text(MAP, encoding="utf-8")
    return read_column_map(path)


def read(column_map, text, name="quiz.csv"):
    return read_mapped_csv(text, name, column_map, MAX_CELL_CHARS, MAX_ANSWER_BYTES, failure_reason)


def test_the_map_says_which_column_is_the_id_the_name_the_email_and_each_item(column_map):
    assert column_map.student_id == "ID number"
    assert column_map.name == ("First name", "Surname") and column_map.email == "Email address"
    assert [(i.column, i.exercise, i.item, i.line) for i in column_map.items] == [
        ("Response 1", "u05-e09", "mass", 6), ("Response 2", "u05-e10", "tau.1", 7)]


def test_each_row_is_one_student_with_their_answers_name_and_email(column_map):
    students, errors = read(column_map, HEADER + "López,Ana,A0123,ana@example.org,m*g,2*m\n"
                                                 "Ruiz,Pablo,A0124,,-,\n")
    assert errors == []
    ana, pablo = students
    assert (ana.id, ana.name, ana.email, ana.source) == ("A0123", "Ana López", "ana@example.org", "quiz.csv")
    assert [(i.exercise, i.item, i.answer, i.line) for i in ana.items] == [
        ("u05-e09", "mass", "m*g", 2), ("u05-e10", "tau.1", "2*m", 2)]
    assert (pablo.id, pablo.email, pablo.items) == ("A0124", "", ())   # "-" and "" are no answer


def test_header_columns_are_matched_without_case_or_surrounding_spaces(column_map):
    students, errors = read(column_map, " surname , FIRST NAME ,id number,email address,response 1,Response 2\n"
                                        "López,Ana,A0123,,m,\n")
    assert errors == [] and students[0].items[0].answer == "m"


def test_a_mapped_column_missing_from_the_header_costs_the_file_and_names_the_map_line(column_map):
    students, errors = read(column_map, "Surname,First name,ID number,Email address,Response 1\nL,A,A1,,m,\n")
    assert students == []
    assert len(errors) == 1 and errors[0].line == 1
    assert "'Response 2'" in errors[0].message and "map.yaml:7: items.Response 2" in errors[0].message


def test_a_bad_row_costs_that_row_and_a_bad_cell_that_item_only(column_map):
    long = "x" * (MAX_CELL_CHARS + 1)
    text = (HEADER + "López,Ana,A0123,,m,\x07\n"       # a control character: the row is skipped
            + "Ruiz,Pablo,,,m,m\n"                     # no id: skipped
            + f"Soto,Eva,A0125,,{long},m\n"            # an overlong answer: that item
            + "Gil,Leo,A0126,,m\n"                     # a short row: its items invalid
            + "Paz,Mar,A0127,,m,g\n"
            + "Paz,Mar,A0127,,m,\n")                   # the same student again: a duplicate item
    students, errors = read(column_map, text)
    by_id = {s.id: s for s in students}
    assert sorted(by_id) == ["A0125", "A0126", "A0127"]
    eva = {i.item: i for i in by_id["A0125"].items}
    assert eva["mass"].problem and "longer than" in eva["mass"].problem and eva["tau.1"].problem is None
    leo = by_id["A0126"].items
    assert [i.problem for i in leo] == ["expected 6 fields, found 5 (quote an answer that holds commas)"] * 2
    mar = {i.item: i for i in by_id["A0127"].items}
    assert mar["mass"].problem_kind == "duplicate" and mar["mass"].lines == (6, 7)
    assert mar["tau.1"].answer == "g" and mar["tau.1"].problem is None
    lines = sorted(e.line for e in errors)
    assert lines == [2, 3, 4, 5, 5, 7]
    assert "control character" in next(e.message for e in errors if e.line == 2)


def _map_error(tmp_path, text):
    path = tmp_path / "map.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ExerciseError) as caught:
        read_column_map(path)
    return caught.value


@pytest.mark.parametrize("text, key, line, message", [
    ("student_id: ID\nitems: {R1: mass}\nexercise: e\ncolour: red\n", "colour", 4, "unknown key"),
    ("name: Name\nitems: {R1: {exercise: e, item: mass}}\n", None, 1, "missing key 'student_id'"),
    ("student_id: ID\n", None, 1, "missing key 'items'"),
    ("student_id: ID\nitems: [R1, R2]\n", "items", 2, "expected a mapping CSV column -> item"),
    ("student_id: ID\nitems:\n  R1: mass\n", "items.R1", 3, "no exercise for this item"),
    ("student_id: ID\nitems:\n  R1: {exercise: e, item: mass, points: 2}\n", "items.R1.points", 3, "unknown key"),
    ("student_id: ID\nitems:\n  R1: {exercise: e}\n", "items.R1", 3, "missing key 'item'"),
    ("student_id: ID\nexercise: e\nitems:\n  R1: mass\n  R2: mass\n", "items.R2", 5, "also held by the column 'R1'"),
    ("student_id: ID\nexercise: e\nitems:\n  ID: mass\n", "items.ID", 4, "used twice"),
    ("student_id: [ID]\nexercise: e\nitems: {R1: mass}\n", "student_id", 1, "expected a text"),
    ("- student_id\n", None, 1, "a column map is a mapping"),
])
def test_a_bad_map_is_one_located_error(tmp_path, text, key, line, message):
    error = _map_error(tmp_path, text)
    assert message in error.message and error.key == key and error.line == line
    assert error.file == str(tmp_path / "map.yaml")


def test_without_a_map_a_csv_is_still_the_long_class_format(tmp_path):
    students, errors = read_answers(LMS / "moodle-responses.csv")
    assert students == [] and "missing columns" in errors[0].message


def test_check_reads_an_lms_export_through_the_map_end_to_end(tmp_path):
    """The Moodle export of tests/data/answers/lms: Ana right, Pablo with z_C = h/3 and his
    mass in kg instead of g, Lucía with an unreadable formula and her mass in kg unwritten."""
    gradebook = tmp_path / "moodle.csv"
    result = run_robodyn("check", str(LMS / "moodle-responses.csv"), "--columns", str(LMS / "moodle-map.yaml"),
                         "--key", str(EXERCISES / "u05-e09.yaml"), "--key", str(EXERCISES / "u05-e10.yaml"),
                         "--gradebook", str(gradebook), "--gradebook-format", "moodle", "--format", "json",
                         "--lang", "en", "--jobs", "1")
    assert result.returncode == 0, result.stderr
    with open(gradebook, encoding="utf-8", newline="") as handle:
        rows = list(csv.reader(handle))
    assert rows == [["ID number", "Email address", "Full name", "u05-e09", "u05-e10", "Total"],
                    ["A0123", "ana@example.org", "Ana López", "3", "1", "4"],
                    ["A0124", "pablo@example.org", "Pablo Ruiz", "1", "0", "1"],
                    ["A0125", "", "Lucía Fernández", "1", "1", "2"]]
    import json
    students = {s["id"]: s for s in json.loads(result.stdout)["students"]}
    pablo = {i["item"]: i for i in students["A0124"]["items"]}
    assert pablo["numeric.mass"]["feedback"] == ("the number is right but the unit is off: "
                                                 "you wrote 2827.43 kg, the key is 2827.43 g")
    lucia = {i["item"]: i for i in students["A0125"]["items"]}
    assert lucia["mass"]["verdict"] == "invalid" and lucia["numeric.mass"]["feedback"].startswith(
        "the value is multiplied by 10^-3")


def test_check_with_a_bad_map_exits_2_with_the_map_line_and_no_traceback(tmp_path):
    bad = tmp_path / "map.yaml"
    bad.write_text("student_id: ID number\nitems: {Response 1: mass}\n", encoding="utf-8")
    result = run_robodyn("check", str(LMS / "moodle-responses.csv"), "--columns", str(bad),
                         "--key", str(EXERCISES / "u05-e09.yaml"))
    assert result.returncode == 2
    assert f"{bad}:2: items.Response 1: no exercise for this item" in result.stderr
    assert "Traceback" not in result.stderr
