"""variants.json: {student: {exercise: {parameter: "95 mm"}}}, written byte-identically for
the same seed, read back with located errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.variants.class_sheets import class_variants
from robodyn.solvers.variants.roster import Student, read_roster
from robodyn.solvers.variants.variants_file import read_variants_file, variants_text

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = [ROOT / "exercises" / "variants" / "u05-e09-variants.yaml",
             ROOT / "exercises" / "variants" / "u05-e10-variants.yaml"]
ROSTER = read_roster(ROOT / "exercises" / "variants" / "roster-30.csv")


@pytest.fixture(scope="module")
def class_text() -> str:
    return variants_text(class_variants(EXERCISES, ROSTER, "robotica-2026").table)


def test_same_seed_gives_a_byte_identical_file(class_text):
    assert variants_text(class_variants(EXERCISES, ROSTER, "robotica-2026").table) == class_text
    assert variants_text(class_variants(EXERCISES, ROSTER, "another seed").table) != class_text


def test_the_contract_shape(class_text):
    data = json.loads(class_text)
    assert list(data) == [s.id for s in ROSTER]
    first = data["A2601"]
    assert set(first) == {"u05-e09v", "u05-e10v"}
    assert list(first["u05-e09v"]) == ["R", "h", "rho"]
    for value in (*first["u05-e09v"].values(), *first["u05-e10v"].values()):
        number, unit = value.split(" ")
        float(number)
        assert unit in ("mm", "kg/m^3", "kg")


def test_a_students_numbers_do_not_change_when_others_join_or_the_order_changes(class_text):
    data = json.loads(class_text)
    others = [Student("Z9", "Nuevo"), *reversed(ROSTER[:5])]
    smaller = json.loads(variants_text(class_variants(EXERCISES, others, "robotica-2026").table))
    for student in ROSTER[:5]:
        assert smaller[student.id] == data[student.id]


def test_read_back(tmp_path, class_text):
    path = tmp_path / "variants.json"
    path.write_text(class_text, encoding="utf-8")
    table = read_variants_file(path)
    assert table["A2601"]["u05-e09v"]["R"].text == json.loads(class_text)["A2601"]["u05-e09v"]["R"]


@pytest.mark.parametrize("content, key", [
    ("[1, 2]", None),
    ('{"A1": {"e": {"R": 95}}}', "A1.e.R"),
    ('{"A1": {"e": {"R": "95 parsecs"}}}', "A1.e.R"),
    ('{"A1": {"e": "95 mm"}}', "A1.e"),
    ("not json", None),
])
def test_bad_variants_files_name_the_key(tmp_path, content, key):
    path = tmp_path / "variants.json"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(ExerciseError) as caught:
        read_variants_file(path)
    assert caught.value.key == key and caught.value.file == str(path)
