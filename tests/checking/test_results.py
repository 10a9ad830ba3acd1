"""Result records: a student's score is the sum of the items'; reports are plain data."""

from __future__ import annotations

import pickle

from robodyn.solvers.checking.answers import FileError
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.results import CheckReport, ItemResult, Settings, StudentResult


def test_student_scores_add_up_their_items():
    items = (ItemResult("e1", "a", "x", "correct", 1.0, 1.0),
             ItemResult("e1", "b", "y", "partial", 1 / 3, 2.0, (Diagnosis("sign"),)))
    student = StudentResult("A1", "Ana", "ana.yaml", items)
    assert student.score == 1.333333 and student.max_score == 3.0


def test_reports_and_settings_pickle_for_the_workers():
    report = CheckReport((StudentResult("A1", "Ana", "a.yaml", ()),), (FileError("b.yaml", 3, "bad"),))
    assert pickle.loads(pickle.dumps(report)) == report
    assert str(report.errors[0]) == "b.yaml:3: bad"
    assert Settings().answer_seconds == 2.0 and Settings().numeric_tolerance == 1e-3
