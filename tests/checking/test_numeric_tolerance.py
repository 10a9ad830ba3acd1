"""The numeric tolerance (default 1e-3 relative, ``tolerance:`` per exercise or per item) and
the named numeric mistakes: only the unit is off, exactly a power of ten."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from robodyn.solvers.checking.answers import AnswerItem
from robodyn.solvers.checking.check import check_item
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.templates.feedback_text import describe

CONE = Path(__file__).resolve().parents[2] / "exercises" / "unidad05" / "u05-e09.yaml"
MASS = 2827.4333882308138   # g: pi R^2 h rho / 3 with R = h = 100 mm, rho = 2700 kg/m^3


@pytest.fixture
def cone(unit_keys):
    return unit_keys["u05-e09"]


def grade(key, item, text):
    return check_item(key, AnswerItem(key.id, item, text))


@pytest.mark.parametrize("factor, verdict", [
    (1.0009, "correct"), (0.9991, "correct"),       # inside 1e-3
    (1.0011, "incorrect"), (0.9989, "incorrect"),   # outside (0.5 % used to pass)
    (1.004, "incorrect"),
])
def test_the_default_tolerance_is_one_part_in_a_thousand(cone, factor, verdict):
    assert grade(cone, "numeric.mass", f"{MASS * factor:.6f} g").verdict == verdict


def test_an_exercise_tolerance_overrides_the_default_and_an_item_one_overrides_both(cone):
    loose = replace(cone, tolerance=0.01)
    assert grade(loose, "numeric.mass", f"{MASS * 1.008:.3f}").verdict == "correct"
    assert grade(loose, "numeric.mass", f"{MASS * 1.012:.3f}").verdict == "incorrect"
    strict_mass = replace(loose, item_tolerances={"numeric.mass": 1e-5})
    assert grade(strict_mass, "numeric.mass", f"{MASS * 1.0001:.3f}").verdict == "incorrect"
    assert grade(strict_mass, "numeric.mass", f"{MASS:.4f}").verdict == "correct"
    # a whole result's tolerance covers its entries: I^1_33 = 8.4823e6 g mm^2
    tensor = replace(cone, item_tolerances={"numeric.inertia.1": 0.02})
    assert grade(tensor, "numeric.inertia.1.3.3", "8.6e6").verdict == "correct"
    assert grade(cone, "numeric.inertia.1.3.3", "8.6e6").verdict == "incorrect"


def test_the_right_number_in_the_wrong_unit_is_named(cone):
    result = grade(cone, "numeric.mass", "2827.43 kg")   # the key is 2827.43 g
    assert result.verdict == "incorrect"
    assert [d.kind for d in result.diagnoses] == ["unit_off"]
    data = result.diagnoses[0].data
    assert (data["got"], data["unit"], data["key_unit"]) == (2827.43, "kg", "g")
    assert data["expected"] == pytest.approx(MASS)
    assert describe(result.diagnoses[0], "en") == (
        "the number is right but the unit is off: you wrote 2827.43 kg, the key is 2827.43 g")
    tensor = grade(cone, "numeric.inertia.1", "[[7.0686e6, 0, 0], [0, 7.0686e6, 0], [0, 0, 8.4823e6]] kg*mm^2")
    assert [d.kind for d in tensor.diagnoses] == ["unit_off"]
    assert tensor.diagnoses[0].data["key_unit"] == "g*mm^2"


def test_the_right_number_in_the_key_unit_written_elsewhere_is_right_not_a_unit_mistake(cone):
    assert grade(cone, "numeric.mass", "2.82743 kg").verdict == "correct"
    assert grade(cone, "numeric.mass", "2827.43 g").verdict == "correct"


@pytest.mark.parametrize("text, exponent", [("2.82743", -3), ("2.82743 g", -3), ("282743", 2),
                                            ("28.2743 kg", 1)])
def test_exactly_a_power_of_ten_is_named_with_its_exponent(cone, text, exponent):
    assert grade(cone, "numeric.mass", text).diagnoses == (Diagnosis("power_of_ten", data={"exponent": exponent}),)


@pytest.mark.parametrize("text", ["2.85", "2.80", "-2.82743"])   # 0.8 %, 1 % off; the sign too
def test_a_power_of_ten_that_is_not_exact_within_the_tolerance_is_just_a_wrong_value(cone, text):
    assert [d.kind for d in grade(cone, "numeric.mass", text).diagnoses] == ["numeric_value"]


def test_a_sign_within_the_tolerance_is_named(cone):
    assert [d.kind for d in grade(cone, "numeric.mass", f"-{MASS:.3f}").diagnoses] == ["sign"]
    assert [d.kind for d in grade(cone, "numeric.mass", f"-{MASS * 1.01:.3f}").diagnoses] == ["numeric_value"]


def _cone_with(tmp_path, text: str) -> Path:
    path = tmp_path / "cone.yaml"
    path.write_text(CONE.read_text(encoding="utf-8") + text, encoding="utf-8")
    return path


def test_the_tolerance_key_is_read_as_a_number_or_an_item_mapping(tmp_path):
    grading = load_exercise(_cone_with(tmp_path, "tolerance: 0.01\n")).grading
    assert (grading.tolerance, dict(grading.item_tolerances)) == (0.01, {})
    grading = load_exercise(_cone_with(tmp_path, "tolerance: {numeric.mass: 2.0e-3, numeric.inertia.1: 0.05}\n")).grading
    assert grading.tolerance is None
    assert dict(grading.item_tolerances) == {"numeric.mass": 0.002, "numeric.inertia.1": 0.05}
    assert load_exercise(CONE).grading.tolerance is None


@pytest.mark.parametrize("text, key, message", [
    ("tolerance: 0\n", "tolerance", "0 is not a relative tolerance between 0 and 1"),
    ("tolerance: 1\n", "tolerance", "1 is not a relative tolerance between 0 and 1"),
    ("tolerance: -0.1\n", "tolerance", "is not a relative tolerance"),
    ("tolerance: .nan\n", "tolerance", "is not finite"),
    ("tolerance: [0.1]\n", "tolerance", "expected a number or a mapping"),
    ("tolerance: one percent\n", "tolerance", "expected a number"),
    ("tolerance: {numeric.mass: 2}\n", "tolerance.numeric.mass", "2 is not a relative tolerance"),
    ("tolerance: {mass: 0.01}\n", "tolerance.mass", "mass is not a numeric item"),
])
def test_a_bad_tolerance_is_a_located_error(tmp_path, text, key, message):
    path = _cone_with(tmp_path, text)
    with pytest.raises(ExerciseError) as caught:
        load_exercise(path)
    error = caught.value
    assert message in error.message and error.key == key
    assert error.line == len(CONE.read_text(encoding="utf-8").splitlines()) + 1
    assert str(path) in str(error)
