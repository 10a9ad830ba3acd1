"""Report outputs: the JSON data, the gradebook (formula injection neutralised), the feedback folder."""

from __future__ import annotations

import csv
import os
import stat

import pytest

from robodyn.solvers.checking.answers import FileError
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.report import feedback_file_names, neutralised, write_gradebook
from robodyn.templates.check_report import report_to_data, write_feedback
from robodyn.solvers.checking.results import CheckReport, ItemResult, StudentResult
from robodyn.solvers.errors import OutputError


def _report(*students):
    return CheckReport(tuple(students), (FileError("bad.yaml", 2, "unknown key"),))


def _student(id_, name="Ana", verdict="partial", score=2 / 3):
    return StudentResult(id_, name, f"{id_}.yaml", (ItemResult("e1", "tau.1", "m*g", verdict, score, 1.0,
                                                              (Diagnosis("sign"),)),))


def test_report_data_follows_the_contract():
    data = report_to_data(_report(_student("A1")), "en")
    (student,) = data["students"]
    assert (student["id"], student["score"], student["max_score"]) == ("A1", 0.6667, 1)
    assert student["items"][0]["feedback"] == "the sign of the whole expression is wrong"
    assert data["errors"] == [{"file": "bad.yaml", "line": 2, "message": "unknown key"}]


def test_cells_that_a_spreadsheet_runs_are_neutralised_and_numbers_are_not():
    for cell in ("=1+1", "+SUM(A1)", "-2+3", "@cmd", "\tx", "\rx", "=HYPERLINK(\"x\")"):
        assert neutralised(cell) == "'" + cell
    for cell in ("-0.5", "+3", "-1e3", "Ana", "", "a=b", 0.5, -1):
        assert neutralised(cell) == cell


def test_the_gradebook_neutralises_student_text(tmp_path):
    path = tmp_path / "grades.csv"
    write_gradebook(path, _report(_student("=cmd|' /C calc'!A0", name="@SUM(1)"), _student("-0.5")))
    rows = list(csv.reader(path.open(encoding="utf-8", newline="")))
    assert rows[1][:2] == ["'=cmd|' /C calc'!A0", "'@SUM(1)"]
    assert rows[2][:2] == ["-0.5", "Ana"] and rows[2][5:] == ["0.6667", "1"]


def test_the_gradebook_is_never_written_over_a_fifo_or_an_input(tmp_path):
    fifo = tmp_path / "grades.csv"
    os.mkfifo(fifo)
    with pytest.raises(OutputError, match="regular file"):
        write_gradebook(fifo, _report(_student("A1")))
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    answer = tmp_path / "a.yaml"
    answer.write_text("x", encoding="utf-8")
    with pytest.raises(OutputError, match="input file"):
        write_gradebook(answer, _report(_student("A1")), protect=[answer])
    assert answer.read_text(encoding="utf-8") == "x"


def test_feedback_names_are_bounded_safe_and_unique():
    long_id = "x" * 300
    names = feedback_file_names(_report(_student("S01"), _student("a/b"), _student("a_b"), _student("../x"),
                                        _student(long_id), _student(long_id + "y")))
    assert names[:4] == ["S01.md", "a_b.md", "a_b-2.md", "_x.md"]
    assert all(len(name.encode()) <= 114 for name in names) and len(set(names)) == len(names)
    assert names[4].startswith("x" * 100 + "-") and names[4] != names[5]


def test_write_feedback_replaces_the_folder_as_a_whole(tmp_path):
    folder = tmp_path / "fb"
    folder.mkdir()
    (folder / "OLD.md").write_text("old", encoding="utf-8")
    written = write_feedback(folder, _report(_student("A1"), _student("A2")), "en")
    assert sorted(p.name for p in folder.iterdir()) == ["A1.md", "A2.md"] == sorted(p.name for p in written)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fb"]   # no temporary folder left
    assert (folder / "A1.md").read_text(encoding="utf-8").startswith("# Feedback for Ana (A1)\n")


def test_the_terminal_table_words_each_item_and_shows_markup_in_names_as_text():
    from rich.console import Console
    from robodyn.templates.check_report import report_table
    console = Console(record=True, width=200)
    console.print(report_table(_report(_student("A1", name="[bold]Eve[/bold] [link=http://x]y[/link]")), "en"))
    text = console.export_text()
    assert "[bold]Eve[/bold]" in text and "[link=http://x]" in text     # shown, not applied
    assert "the sign of the whole expression is wrong" in text and "0.6667/1" in text
