"""A batch goes on whatever one file does: exceptions, a dying worker, a duplicated id."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from robodyn.solvers.checking import batch
from robodyn.solvers.checking.batch import check_batch
from robodyn.solvers.checking.answers import FileError
from robodyn.solvers.time_limit import command_time_limit, current_stage


def _answer(folder: Path, name: str, student: str, text: str = "m1 + m2 + m3") -> Path:
    path = folder / name
    path.write_text(f"student: {{id: {student}, name: N{student}}}\nanswers:\n  u05-e10: {{M.1.1: '{text}'}}\n",
                    encoding="utf-8")
    return path


@pytest.fixture
def keys(unit_keys):
    return {"u05-e10": unit_keys["u05-e10"]}


def test_results_keep_the_order_of_the_files(tmp_path, keys):
    files = [_answer(tmp_path, f"{n}.yaml", f"S{n}") for n in (3, 1, 2)]
    report = check_batch(files, keys, jobs=2)
    assert [s.id for s in report.students] == ["S3", "S1", "S2"]
    assert all(s.items[0].verdict == "correct" for s in report.students) and report.errors == ()


def test_the_same_id_in_two_files_is_graded_once_from_the_first_file(tmp_path, keys):
    first = _answer(tmp_path, "b.yaml", "A1")
    second = _answer(tmp_path, "a.yaml", "A1", "m2")
    report = check_batch([first, second], keys, jobs=1)
    assert [(s.id, s.source) for s in report.students] == [("A1", str(first))]
    (error,) = report.errors
    assert error.file == str(second) and str(first) in error.message and "only the first" in error.message


def test_an_exception_while_reading_one_file_is_that_files_error(tmp_path, keys, monkeypatch):
    good, bad = _answer(tmp_path, "good.yaml", "G1"), _answer(tmp_path, "bad.yaml", "B1")
    real = batch.read_answers

    def flaky(path):
        if Path(path).name == "bad.yaml":
            raise RecursionError("maximum recursion depth exceeded")
        return real(path)

    monkeypatch.setattr(batch, "read_answers", flaky)
    report = check_batch([bad, good], keys, jobs=1)
    assert [s.id for s in report.students] == ["G1"]
    assert [(e.file, e.message) for e in report.errors] == [(str(bad), "cannot be graded: it is nested too deeply")]


def test_a_worker_that_dies_is_replaced_and_its_file_reported(tmp_path, keys, monkeypatch):
    files = [_answer(tmp_path, f"s{n}.yaml", f"S{n}") for n in range(4)]
    files.insert(1, _answer(tmp_path, "die.yaml", "D1"))
    real = batch.read_answers

    def deadly(path):
        if Path(path).name == "die.yaml":
            os._exit(9)     # the worker process dies, as the OOM killer would make it
        return real(path)

    monkeypatch.setattr(batch, "read_answers", deadly)   # inherited by the forked workers
    report = check_batch(files, keys, jobs=2)
    assert [s.id for s in report.students] == ["S0", "S1", "S2", "S3"]
    (error,) = report.errors
    assert error.file == str(files[1]) and "died" in error.message


def test_two_deadly_files_among_many_are_both_reported_and_the_rest_graded(tmp_path, keys, monkeypatch):
    files = [_answer(tmp_path, f"s{n:02}.yaml", f"S{n}") for n in range(8)]
    files[2] = _answer(tmp_path, "die-a.yaml", "D1")
    files[6] = _answer(tmp_path, "die-b.yaml", "D2")
    real = batch.read_answers

    def deadly(path):
        if Path(path).name.startswith("die"):
            os._exit(9)
        return real(path)

    monkeypatch.setattr(batch, "read_answers", deadly)
    report = check_batch(files, keys, jobs=2)
    assert [s.id for s in report.students] == ["S0", "S1", "S3", "S4", "S5", "S7"]
    assert [Path(e.file).name for e in report.errors] == ["die-a.yaml", "die-b.yaml"]


def test_each_file_is_graded_as_a_named_stage(tmp_path, keys, monkeypatch):
    path = _answer(tmp_path, "ana.yaml", "A1")
    seen = []
    real = batch.check_student

    def spy(student, keys, settings, started=None):
        seen.append(current_stage())
        return real(student, keys, settings, started)

    monkeypatch.setattr(batch, "check_student", spy)
    check_batch([path], keys, jobs=1)
    assert seen == [f"grading {path}"]


def test_workers_do_not_inherit_the_commands_time_limit(tmp_path, keys, monkeypatch):
    from robodyn.solvers import time_limit as limits

    def report_limits(path):   # runs in the forked worker: what limits does it carry?
        return [], [FileError(str(path), None, f"limits={len(limits._active)} stages={len(limits._stages)}")]

    monkeypatch.setattr(batch, "read_answers", report_limits)
    files = [_answer(tmp_path, f"{n}.yaml", f"S{n}") for n in range(2)]
    with command_time_limit(600):
        report = check_batch(files, keys, jobs=2)
    assert [e.message for e in report.errors] == ["limits=0 stages=0"] * 2


def test_a_file_that_uses_up_its_budget_has_its_other_answers_invalid_and_the_batch_goes_on(
        tmp_path, keys, monkeypatch):
    from robodyn.solvers.checking import check
    from robodyn.solvers.checking.results import Settings
    slow = tmp_path / "slow.yaml"
    slow.write_text("student: {id: S1, name: NS1}\nanswers:\n  u05-e10: {M.1.1: 'm1 + m2 + m3', "
                    "M.2.2: 'm2', M.3.3: 'm3', tau.1: 'x'}\n", encoding="utf-8")
    good = _answer(tmp_path, "good.yaml", "G1")
    ticks = iter(range(0, 1000, 10))   # a clock that moves 10 s each time it is read
    monkeypatch.setattr(check, "monotonic", lambda: next(ticks))
    report = check_batch([slow, good], keys, jobs=1, settings=Settings(file_seconds=25))
    first, second = report.students
    # read at 0 (deadline 25): answers start at 10 and 20; at 30 the rest is past the budget
    assert [(i.item, i.verdict) for i in first.items][:2] == [("M.1.1", "correct"), ("M.2.2", "incorrect")]
    assert [(i.verdict, i.score, i.max_score) for i in first.items[2:]] == [("invalid", 0, 1)] * 2
    assert {i.diagnoses[0].kind for i in first.items[2:]} == {"file_timeout"}
    assert first.items[2].diagnoses[0].data == {"seconds": 25}
    assert second.id == "G1" and second.items[0].verdict == "correct"   # its own budget


def test_jobs_never_exceed_the_cpus(monkeypatch, tmp_path):
    files = [_answer(tmp_path, f"s{n}.yaml", f"S{n}") for n in range(3)]
    seen = []
    monkeypatch.setattr(batch.os, "cpu_count", lambda: 2)
    monkeypatch.setattr(batch, "_pooled", lambda tasks, keys, settings, jobs, advance:
                        seen.append(jobs) or [([], []) for _ in tasks])
    batch.check_batch(files, {}, jobs=100_000)
    assert seen == [2]
