"""Reading answer files: YAML per student, class CSV, and every way a file can be bad."""

from __future__ import annotations

from pathlib import Path

import pytest

from robodyn.solvers.checking.answers import AnswerItem, answer_files, read_answers
from robodyn.solvers.errors import ExerciseError

DATA = Path(__file__).resolve().parents[1] / "data" / "answers"


def test_a_student_yaml_gives_every_answer_with_its_line():
    (student,), errors = read_answers(DATA / "class" / "S01.yaml")
    assert errors == []
    assert (student.id, student.name) == ("S01", "Lucía Fernández")
    assert student.items[0] == AnswerItem(
        "u05-e10", "tau.1",
        "(m1+m2+m3)*d1_ddot - m3*(L3+l3)*(theta2_ddot*sin(theta2) + theta2_dot**2*cos(theta2))", 5)
    assert [(i.exercise, i.item, i.line) for i in student.items[1:]] == [
        ("u05-e10", "M.1.1", 6), ("u05-e10", "G.2", 7), ("u05-e09", "center_of_mass", 9),
        ("u05-e09", "numeric.mass", 10)]
    assert student.items[3].answer == r"\begin{pmatrix} 0 \\ 0 \\ \frac{h}{4} \end{pmatrix}"


def test_a_yaml_number_counts_as_its_text():
    (student,), _ = read_answers(DATA / "class" / "S02.yaml")
    answers = {item.item: item.answer for item in student.items}
    # 2827.430 as a float would be "2827.43"; 0 would be the int 0
    assert answers["numeric.mass"] == "2827.430"
    assert answers["center_of_mass.1"] == "0"


def test_a_class_csv_with_a_bom_groups_rows_by_student():
    students, errors = read_answers(DATA / "class" / "class.csv")
    assert errors == []
    assert [(s.id, s.name) for s in students] == [("S10", "Ana López"), ("S11", "Juan Pérez")]
    assert [(i.item, i.answer, i.line) for i in students[0].items] == [
        ("M.1.1", "m1 + m2 + m3", 2), ("G.2", "g*m3*(L3 + l3)*cos(theta2)", 4)]


@pytest.mark.parametrize("name, line, words", [
    ("latin1.yaml", 1, "not UTF-8"),
    ("missing-column.csv", 1, "missing column student_name"),
])
def test_a_bad_file_is_one_located_error_and_no_students(name, line, words):
    students, errors = read_answers(DATA / "bad" / name)
    assert students == []
    (error,) = errors
    assert error.file == str(DATA / "bad" / name)
    assert error.line == line
    assert words in error.message


def test_an_item_answered_twice_is_invalid_with_both_lines_and_the_rest_is_read():
    (student,), (error,) = read_answers(DATA / "bad" / "duplicate.yaml")
    assert student.id == "B01"
    (item,) = student.items
    assert (item.item, item.line) == ("tau.1", 4) and "lines 4 and 5" in item.problem
    assert error.line == 5 and "duplicate key" in error.message and "lines 4 and 5" in error.message


def test_a_duplicate_key_keeps_the_other_answers_of_the_file(tmp_path):
    path = tmp_path / "twice.yaml"
    path.write_text("student: {id: D1}\nanswers:\n  e1:\n    tau.1: a\n    M.1.1: b\n    tau.1: c\n"
                    "  e2:\n    G: d\n  e1:\n    M.2.2: e\n    M.1.1: f\n", encoding="utf-8")
    (student,), errors = read_answers(path)
    found = {(i.exercise, i.item): (i.answer, i.line, i.problem) for i in student.items}
    assert found[("e1", "M.2.2")] == ("e", 10, None) and found[("e2", "G")] == ("d", 8, None)
    assert "lines 4 and 6" in found[("e1", "tau.1")][2] and "lines 5 and 11" in found[("e1", "M.1.1")][2]
    assert sorted(e.line for e in errors) == [6, 11]


def test_a_line_with_a_syntax_error_costs_that_answer_only():
    (student,), (error,) = read_answers(DATA / "bad" / "syntax.yaml")
    assert student.id == "B02"
    broken, kept = student.items
    assert (broken.item, broken.line, broken.answer) == ("tau.1", 4, "m1: d1_ddot")
    assert broken.problem_kind == "yaml_syntax" and "mapping values" in broken.problem
    assert (kept.item, kept.answer, kept.problem) == ("M.1.1", "m1", None)
    assert error.line == 4 and "YAML syntax error" in error.message


@pytest.mark.parametrize("broken", ['    tau.1: "m1*g', "    M.1.1: [[a, b]", "    G: a: b",
                                    "    tau.2: {x", "    t: 'it''s", '    t: "a\\q"', "\tM: 1"])
def test_typical_broken_lines_are_mended_one_by_one(tmp_path, broken):
    path = tmp_path / "broken.yaml"
    path.write_text("student: {id: A1, name: Ana}\nanswers:\n  e1:\n    mass: m\n" + broken
                    + "\n    com.1: '0'\n  e2:\n    tau.1: x\n", encoding="utf-8")
    (student,), errors = read_answers(path)
    graded = {(i.exercise, i.item): i.answer for i in student.items if i.problem is None}
    assert graded == {("e1", "mass"): "m", ("e1", "com.1"): "0", ("e2", "tau.1"): "x"}
    assert [e.line for e in errors] == [5]


def test_a_file_without_a_readable_student_id_is_lost_whole(tmp_path):
    path = tmp_path / "noid.yaml"
    path.write_text("student: {name: Ana}\nanswers: {e1: {mass: m}}\n", encoding="utf-8")
    students, (error,) = read_answers(path)
    assert students == [] and error.line == 1 and "'id'" in error.message


def test_a_duplicate_csv_row_makes_that_item_invalid_with_both_lines():
    students, (error,) = read_answers(DATA / "bad" / "duplicate-row.csv")
    assert [s.id for s in students] == ["S30", "S31"]
    (item,) = students[0].items
    assert item.line == 2 and "lines 2 and 4" in item.problem
    assert error.line == 4 and "duplicate key" in error.message and "line 2" in error.message


def test_a_csv_row_with_too_many_fields_costs_that_item_only(tmp_path):
    path = tmp_path / "class.csv"
    path.write_text("student_id,student_name,exercise,item,answer\nS1,Ana,e1,tau.1,a,b\n"
                    "S1,Ana,e1,tau.2,m\n", encoding="utf-8")
    (student,), (error,) = read_answers(path)
    assert [(i.item, bool(i.problem)) for i in student.items] == [("tau.1", True), ("tau.2", False)]
    assert error.line == 2 and "expected 5 fields, found 6" in error.message


def test_an_answer_that_is_a_yaml_list_is_flagged_not_guessed(tmp_path):
    path = tmp_path / "list.yaml"
    path.write_text("student: {id: L1}\nanswers:\n  u05-e10: {G: [0, 1, 0]}\n", encoding="utf-8")
    (student,), (error,) = read_answers(path)
    assert student.items[0].problem and student.items[0].answer == ""
    assert error.line == 3 and "an answer is a text" in error.message


def test_unknown_top_level_keys_are_errors(tmp_path):
    path = tmp_path / "extra.yaml"
    path.write_text("student: {id: X}\nanswers: {}\ngrade: 10\n", encoding="utf-8")
    (student,), (error,) = read_answers(path)
    assert error.line == 3 and "unknown key" in error.message and student.id == "X"


def test_folders_expand_to_answer_files_and_skip_exercise_files():
    found = answer_files([DATA])
    names = sorted(p.name for p in found)
    assert "cuboid-frames.yaml" not in names          # an exercise file (no 'student:')
    assert {"S01.yaml", "S02.yaml", "class.csv", "duplicate.yaml", "latin1.yaml"} <= set(names)


def test_a_missing_path_is_an_error():
    with pytest.raises(ExerciseError, match="no such file"):
        answer_files([DATA / "nowhere.yaml"])


def test_a_control_character_written_as_a_yaml_escape_is_refused(tmp_path):
    path = tmp_path / "esc.yaml"
    path.write_text('student: {id: A1, name: "x\\e]0;title\\a"}\nanswers:\n  e1: {tau.1: "m"}\n',
                    encoding="utf-8")
    students, errors = read_answers(path)
    assert students == [] and [(e.line, "U+001B" in e.message) for e in errors] == [(1, True)]


def test_a_fifo_is_refused_without_waiting_for_a_writer(tmp_path):
    import os
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    students, errors = read_answers(fifo)
    assert students == [] and "not a regular file" in errors[0].message


def test_a_file_over_the_size_limit_is_refused(tmp_path, monkeypatch):
    from robodyn.solvers.checking import answers
    monkeypatch.setattr(answers, "MAX_ANSWER_BYTES", 64)
    path = tmp_path / "big.yaml"
    path.write_text("student: {id: A1}\nanswers: {e1: {tau.1: m}}\n" + "#" * 64, encoding="utf-8")
    assert read_answers(path)[1][0].message.startswith("is larger than 64 bytes, the limit")


def test_infinite_yaml_numbers_are_no_answers(tmp_path):
    path = tmp_path / "nan.yaml"
    path.write_text("student: {id: A1}\nanswers:\n  e1: {numeric.mass: .nan, numeric.x: -.inf, numeric.y: 1.5}\n",
                    encoding="utf-8")
    (student,), errors = read_answers(path)
    assert [e.line for e in errors] == [3, 3]
    assert [(i.answer, i.problem) for i in student.items] == [
        ("", ".nan is not a finite number"), ("", "-.inf is not a finite number"), ("1.5", None)]


def test_a_huge_csv_cell_is_that_items_problem_and_the_class_is_read(tmp_path):
    path = tmp_path / "class.csv"
    path.write_text("student_id,student_name,exercise,item,answer\n"
                    f"S1,Ana,e1,tau.1,{'m' * 200_000}\nS1,Ana,e1,tau.2,m\nS2,Bea,e1,tau.1,m\n"
                    f"S3,{'x' * 200_000},e1,tau.1,m\n", encoding="utf-8")
    students, errors = read_answers(path)
    assert [s.id for s in students] == ["S1", "S2"]
    assert [(i.item, i.answer, bool(i.problem)) for i in students[0].items] == [("tau.1", "", True),
                                                                               ("tau.2", "m", False)]
    assert [(e.line, e.message) for e in errors] == [
        (2, "e1 tau.1: the answer is longer than 131072 characters"),
        (5, "the student_name cell is longer than 131072 characters; the row is skipped")]


def test_reading_one_file_is_bounded_in_time(tmp_path, monkeypatch):
    from robodyn.solvers.checking import answers
    monkeypatch.setattr(answers, "READ_SECONDS", 0.05)
    laughs = "".join(f"{x}: &{x} [" + ",".join([f"*{p}"] * 9) + "]\n" for p, x in zip("abcdefgh", "bcdefghi"))
    path = tmp_path / "laughs.yaml"
    path.write_text("student: {id: L1}\na: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n" + laughs
                    + "answers: {e1: {tau.1: *i}}\n", encoding="utf-8")
    students, errors = read_answers(path)
    # the reader's alias budget refuses it before the time limit has to: either way, quickly
    assert students == [] and errors[0].file == str(path)
    assert "aliases expand" in errors[0].message or "takes more than 0.05 s" in errors[0].message


def test_scanning_a_folder_reads_through_the_one_bounded_reader(tmp_path, monkeypatch):
    from robodyn.solvers.checking import answers
    (tmp_path / "ana.yaml").write_text("student: {id: A1}\nanswers: {}\n", encoding="utf-8")
    (tmp_path / "exercise.yaml").write_text("id: e1\n", encoding="utf-8")
    (tmp_path / "locked.yaml").write_text("id: e2\n", encoding="utf-8")
    read = []
    real = answers.read_bytes

    def reader(path, limit):
        read.append((Path(path).name, limit))
        if Path(path).name == "locked.yaml":   # whatever the reader refuses is reported, not skipped
            raise ExerciseError(None, "cannot be read (Permission denied)", file=str(path))
        return real(path, limit)

    monkeypatch.setattr(answers, "read_bytes", reader)
    assert sorted(p.name for p in answer_files([tmp_path])) == ["ana.yaml", "locked.yaml"]
    assert sorted(read) == [(name, answers.MAX_ANSWER_BYTES)
                            for name in ("ana.yaml", "exercise.yaml", "locked.yaml")]

