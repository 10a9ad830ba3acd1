"""Numeric answers (``numeric.<path>``): numbers with units, within the tolerance, finite."""

from __future__ import annotations

import pytest

from robodyn.solvers.checking.answers import AnswerItem
from robodyn.solvers.checking.check import check_item
from robodyn.solvers.checking.numeric import judge_numeric, split_unit
from robodyn.solvers.checking.results import Settings
from robodyn.solvers.checking.targets import resolve
from robodyn.solvers.errors import ExpressionError


@pytest.fixture
def keys(unit_keys):
    return unit_keys


def grade(keys, exercise, item, text, settings=Settings()):
    return check_item(keys.get(exercise), AnswerItem(exercise, item, text), settings)


@pytest.mark.parametrize("text, verdict", [
    ("2827.43 g", "correct"),          # the seed's number
    ("2.83 kg", "correct"),            # 0.09 % off, answers are rounded
    ("2827.43", "correct"),            # no unit: the exercise's units (g)
    ("2850 g", "incorrect"),           # 0.8 % off
    ("2.82743", "incorrect"),          # kg written without the unit
    ("2827.43 mm", "invalid"),         # not a mass
])
def test_numeric_mass_of_the_cone_with_units_and_tolerance(keys, text, verdict):
    assert grade(keys, "u05-e09", "numeric.mass", text).verdict == verdict


def test_numeric_inertia_matrix_in_other_units(keys):
    # 7.0686e6 g mm^2 = 7.0686e-3 kg m^2
    text = "[[7.0686e-3, 0, 0], [0, 7.0686e-3, 0], [0, 0, 8.4823e-3]] kg*m^2"
    assert grade(keys, "u05-e09", "numeric.inertia.1", text).verdict == "correct"
    assert grade(keys, "u05-e09", "numeric.inertia.1.3.3", "8.4823e6 g mm^2").verdict == "correct"


def test_split_unit_keeps_the_number_and_the_unit_apart():
    assert split_unit("7.0686e6 g*mm^2") == ("7.0686e6", "g*mm^2")
    assert split_unit("7.0686e6 g mm^2") == ("7.0686e6", "g*mm^2")
    assert split_unit("[[1, 0], [0, 2]] kg") == ("[[1, 0], [0, 2]]", "kg")
    assert split_unit("2827.43") == ("2827.43", "")


@pytest.mark.parametrize("text", ["1e400", "exp(1000)", "1e309", "-1e309 g",
                                  "[[1e400, 0, 0], [0, 1, 0], [0, 0, 1]]"])
def test_a_number_that_is_not_finite_is_invalid_with_a_reason(keys, text):
    item = "numeric.inertia.1" if text.startswith("[[") else "numeric.mass"
    result = grade(keys, "u05-e09", item, text)
    assert result.verdict == "invalid" and result.score == 0
    assert [d.kind for d in result.diagnoses] == ["not_finite"]


def test_judge_numeric_gives_the_verdict_the_fraction_and_a_diagnosis(keys):
    key = keys["u05-e09"]
    target = resolve(key, "numeric.mass")
    assert judge_numeric(key, target, "2827.43 g", Settings()) == ("correct", 1.0, [], [])
    verdict, fraction, diagnoses, notes = judge_numeric(key, target, "-2827.43", Settings())
    assert (verdict, fraction, [d.kind for d in diagnoses], notes) == ("incorrect", 0.0, ["sign"], [])
    with pytest.raises(ExpressionError, match="not a unit of mass"):
        judge_numeric(key, target, "2827.43 mm", Settings())


def test_a_trailing_word_that_is_no_unit_stays_with_the_number():
    assert split_unit("12 kg") == ("12", "kg")
    assert split_unit("3 apples") == ("3 apples", "")
