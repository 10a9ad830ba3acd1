"""The roster: CSV student_id,name[,email]; every problem located by line; unsafe ids refused."""

from __future__ import annotations

from pathlib import Path

import pytest

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.variants.roster import read_roster, safe_student_id

ROOT = Path(__file__).resolve().parents[2]


def test_the_example_roster_reads_30_students_with_their_accents():
    students = read_roster(ROOT / "exercises" / "variants" / "roster-30.csv")
    assert len(students) == 30
    assert students[0].id == "A2601" and students[0].name == "Lucía Fernández García"
    assert students[11].name == "Ríos, Pablo"            # a quoted comma
    assert students[0].line == 2 and students[-1].line == 31
    assert students[0].email.endswith("@alumnos.example.edu")


def test_a_bom_and_no_email_column(tmp_path):
    path = tmp_path / "class.csv"
    path.write_bytes("\ufeffstudent_id,name\nX1,Iñaki\n".encode("utf-8"))
    assert [(s.id, s.name, s.email) for s in read_roster(path)] == [("X1", "Iñaki", "")]


@pytest.mark.parametrize("text, line, words", [
    ("student_id,name\n../../etc/passwd,Eve\n", 2, "not a safe file name"),
    ("student_id,name\nA1,Ana\nkey,Eve\n", 3, "not a safe file name"),
    ("student_id,name\nA1,Ana\nNUL.txt,Eve\n", 3, "not a safe file name"),
    ("student_id,name\n.hidden,Eve\n", 2, "not a safe file name"),
    ("student_id,name\nA 1,Eve\n", 2, "not a safe file name"),
    ("student_id,name\nA1,Ana\na1,Eve\n", 3, "also on line 2"),
    ("student_id,name\nA1,\n", 2, "empty name"),
    ("student_id,name\n,Ana\n", 2, "empty student_id"),
    ("student_id,name\nA1,Ana,extra\n", 2, "expected 2 fields"),
    ("id,name\nA1,Ana\n", 1, "unknown column 'id'"),
    ("student_id,email\nA1,a@x\n", 1, "missing column 'name'"),
    ("student_id,name\n", 1, "lists no students"),
    ("", 1, "empty"),
])
def test_bad_rosters_are_located_by_line(tmp_path, text, line, words):
    path = tmp_path / "class.csv"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ExerciseError) as caught:
        read_roster(path)
    assert caught.value.line == line and words in caught.value.message
    assert caught.value.file == str(path)


def test_a_roster_that_is_not_utf8_is_located(tmp_path):
    path = tmp_path / "class.csv"
    path.write_bytes("student_id,name\nA1,Ana\nA2,Mu\xf1oz\n".encode("latin-1"))
    with pytest.raises(ExerciseError, match="not UTF-8") as caught:
        read_roster(path)
    assert caught.value.line == 3


def test_safe_ids():
    assert all(map(safe_student_id, ["A0123", "ana.lopez", "x_1-2"]))
    assert not any(map(safe_student_id, ["", "a/b", "a\\b", "..", "key", "Variants", "con", "a.", "é1", "x" * 65]))
