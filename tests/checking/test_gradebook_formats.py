"""``--gradebook-format``: the item CSV (default, unchanged), its JSON twin, and the Moodle and
Canvas grade import CSVs (one row per student, one column per exercise, a total), each read
back with Python's csv module."""

from __future__ import annotations

import csv
import json

import pytest

from robodyn.solvers.checking.report import GRADEBOOK_COLUMNS, write_gradebook
from robodyn.solvers.checking.results import CheckReport, ItemResult, StudentResult
from robodyn.solvers.errors import OutputError


def _item(exercise, item, score, max_score=1.0, verdict=None):
    verdict = verdict or ("correct" if score == max_score else "partial" if score else "incorrect")
    return ItemResult(exercise, item, "x", verdict, score, max_score)


@pytest.fixture
def report():
    ana = StudentResult("A0123", "Ana López", "a.yaml", (
        _item("u05-e09", "mass", 1), _item("u05-e09", "inertia.1", 2, 2),
        _item("u05-e10", "tau.1", 0.857142857)), email="ana@example.org")
    pablo = StudentResult("A0124", "=HYPERLINK(\"x\")", "b.yaml", (_item("u05-e10", "tau.1", 0),
                                                                   _item("u05-e10", "G", 1)))
    nobody = StudentResult("S30", "", "s30.yaml", ())   # none of their answers could be used
    return CheckReport((ana, pablo, nobody), ())


def _rows(path):
    with open(path, encoding="utf-8", newline="") as handle:
        return list(csv.reader(handle))


def test_the_default_gradebook_is_the_item_csv_as_before(tmp_path, report):
    path = tmp_path / "grades.csv"
    write_gradebook(path, report, protect=())
    rows = _rows(path)
    assert rows[0] == list(GRADEBOOK_COLUMNS)
    assert rows[1] == ["A0123", "Ana López", "u05-e09", "mass", "correct", "1", "1"]
    assert rows[3] == ["A0123", "Ana López", "u05-e10", "tau.1", "partial", "0.8571", "1"]
    assert rows[4][1] == "'=HYPERLINK(\"x\")"
    assert rows[-1] == ["S30", "", "", "", "invalid", "0", "0"]
    write_gradebook(tmp_path / "again.csv", report, protect=(), format="csv")
    assert (tmp_path / "again.csv").read_bytes() == path.read_bytes()


def test_the_json_gradebook_holds_the_same_rows_as_objects(tmp_path, report):
    path = tmp_path / "grades.json"
    write_gradebook(path, report, protect=(), format="json")
    data = json.loads(path.read_text(encoding="utf-8"))
    assert data[0] == {"student_id": "A0123", "student_name": "Ana López", "exercise": "u05-e09",
                       "item": "mass", "verdict": "correct", "score": 1, "max_score": 1}
    assert data[2]["score"] == 0.8571 and data[4]["student_name"] == "=HYPERLINK(\"x\")"
    assert len(data) == 6 and data[-1]["verdict"] == "invalid"


def test_the_moodle_gradebook_has_an_identifier_one_column_per_exercise_and_a_total(tmp_path, report):
    path = tmp_path / "moodle.csv"
    write_gradebook(path, report, protect=(), format="moodle")
    rows = _rows(path)
    assert rows == [
        ["ID number", "Email address", "Full name", "u05-e09", "u05-e10", "Total"],
        ["A0123", "ana@example.org", "Ana López", "3", "0.8571", "3.8571"],
        ["A0124", "", "'=HYPERLINK(\"x\")", "0", "1", "1"],
        ["S30", "", "", "0", "0", "0"],
    ]


def test_the_canvas_gradebook_has_its_five_columns_and_a_points_possible_row(tmp_path, report):
    path = tmp_path / "canvas.csv"
    write_gradebook(path, report, protect=(), format="canvas")
    rows = _rows(path)
    assert rows[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "u05-e09", "u05-e10",
                       "Final Points"]
    assert rows[1][0].strip() == "Points Possible"
    assert rows[1][1:] == ["", "", "", "", "3", "2", "5"]   # the most any student's items are worth
    assert rows[2] == ["Ana López", "", "A0123", "ana@example.org", "", "3", "0.8571", "3.8571"]
    # no email: the student id is the login; no name: the id is the student
    assert rows[3][2:4] == ["A0124", "A0124"] and rows[3][0] == "'=HYPERLINK(\"x\")"
    assert rows[4] == ["S30", "", "S30", "S30", "", "0", "0", "0"]


def test_an_lms_gradebook_is_never_written_over_an_input(tmp_path, report):
    answers = tmp_path / "answers.csv"
    answers.write_text("keep me", encoding="utf-8")
    with pytest.raises(OutputError):
        write_gradebook(answers, report, protect=(answers,), format="moodle")
    assert answers.read_text(encoding="utf-8") == "keep me"


def test_the_email_comes_from_the_answer_file_yaml_or_class_csv(tmp_path):
    from robodyn.solvers.checking.answers import read_answers
    ana = tmp_path / "ana.yaml"
    ana.write_text('student: {id: A0123, name: "Ana López", email: " ana@example.org "}\n'
                   'answers: {u05-e09: {mass: "m"}}\n', encoding="utf-8")
    bad = tmp_path / "bad.yaml"
    bad.write_text("student:\n  id: A0124\n  email: [a, b]\nanswers: {u05-e09: {mass: m}}\n", encoding="utf-8")
    klass = tmp_path / "class.csv"
    klass.write_text("student_id,student_name,exercise,item,answer,email\n"
                     "S01,Lucía,u05-e09,mass,m,\n"
                     "S01,Lucía,u05-e09,center_of_mass,\"[0, 0, h/4]\",lucia@example.org\n"
                     "S02,Pablo,u05-e09,mass,m,\n", encoding="utf-8")
    (student,), errors = read_answers(ana)
    assert student.email == "ana@example.org" and errors == []
    (student,), errors = read_answers(bad)
    assert student.email == "" and len(student.items) == 1
    assert [(e.line, e.message.split(":")[0]) for e in errors] == [(3, "student.email")]
    students, errors = read_answers(klass)
    assert [(s.id, s.email) for s in students] == [("S01", "lucia@example.org"), ("S02", "")] and errors == []
