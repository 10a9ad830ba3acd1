"""`robodyn check --variants`: each student graded against their own numbers; an answer right
for a neighbour's numbers is rejected and flagged (feedback, gradebook column, summary)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robodyn.cli.main import app
from robodyn.solvers.checking.variant_keys import load_variant_keys
from robodyn.solvers.checking.targets import resolve
from robodyn.solvers.variants.class_sheets import class_variants
from robodyn.solvers.variants.roster import Student
from robodyn.solvers.variants.variants_file import variants_text

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = [ROOT / "exercises" / "variants" / "u05-e09-variants.yaml",
             ROOT / "exercises" / "variants" / "u05-e10-variants.yaml"]
CLASS = [Student("S1", "Ana López"), Student("S2", "Íñigo Sanz"), Student("S3", "Carla Vidal")]
runner = CliRunner()


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    folder = tmp_path_factory.mktemp("variants")
    variants = folder / "variants.json"
    variants.write_text(variants_text(class_variants(EXERCISES, CLASS, "check-test").table), encoding="utf-8")
    keys = load_variant_keys(EXERCISES, variants).students

    def value(student, exercise, item):
        return float(resolve(keys[student][exercise], item).value)
    mass = {s.id: value(s.id, "u05-e09v", "numeric.mass") for s in CLASS}
    tau = {s.id: value(s.id, "u05-e10v", "numeric.tau.1") for s in CLASS}
    assert len({round(m, 3) for m in mass.values()}) == 3      # three different cones
    answers = folder / "answers"
    answers.mkdir()

    def answer(student, name, mass_text, tau_text):
        (answers / f"{student}.yaml").write_text(
            f"student: {{id: {student}, name: \"{name}\"}}\nanswers:\n"
            f"  u05-e09v: {{numeric.mass: \"{mass_text}\"}}\n"
            f"  u05-e10v: {{numeric.tau.1: \"{tau_text}\"}}\n", encoding="utf-8")
    answer("S1", "Ana López", f"{mass['S1']:.6g} g", f"{tau['S1']:.6g}")          # right, own numbers
    answer("S2", "Íñigo Sanz", f"{mass['S1'] / 1000:.6g} kg", f"{tau['S2']:.6g}")  # S1's mass
    answer("S3", "Carla Vidal", "1 g", f"{tau['S3']:.6g}")                        # just wrong
    answer("X9", "Nadie", "1 g", "1")                                              # not in the file
    return folder, variants, answers


def run(setup, *extra):
    folder, variants, answers = setup
    return runner.invoke(app, ["check", str(answers), "--key", str(EXERCISES[0]), "--key", str(EXERCISES[1]),
                               "--variants", str(variants), "--lang", "en", *extra])


def test_own_numbers_accepted_neighbours_rejected_and_flagged(setup, tmp_path):
    gradebook = tmp_path / "grades.csv"
    result = run(setup, "--format", "json", "--gradebook", str(gradebook))
    assert result.exit_code == 1                         # X9 is an error; the rest is graded
    data = json.loads(result.stdout)
    verdicts = {(s["id"], i["item"]): i for s in data["students"] for i in s["items"]}
    assert verdicts[("S1", "numeric.mass")]["verdict"] == "correct"
    assert verdicts[("S1", "numeric.tau.1")]["verdict"] == "correct"
    copied = verdicts[("S2", "numeric.mass")]
    assert copied["verdict"] == "incorrect"
    assert "right for those of S1" in copied["feedback"]
    assert verdicts[("S2", "numeric.tau.1")]["verdict"] == "correct"
    assert "right for those of" not in verdicts[("S3", "numeric.mass")]["feedback"]
    assert {s["id"] for s in data["students"]} == {"S1", "S2", "S3"}
    assert any("student 'X9' is not in the variants file" in e["message"] for e in data["errors"])
    assert "variants: 1 answers of 1 students are wrong for their own numbers" in result.stderr
    assert "S2 answered with the numbers of S1: u05-e09v numeric.mass" in result.stderr
    rows = list(csv.DictReader(gradebook.open(encoding="utf-8")))
    column = {(r["student_id"], r["item"]): r["fits_variant_of"] for r in rows}
    assert column[("S2", "numeric.mass")] == "S1"
    assert column[("S1", "numeric.mass")] == "" and column[("S3", "numeric.mass")] == ""


def test_without_variants_everyone_is_graded_against_the_files_values(setup):
    folder, variants, answers = setup
    result = runner.invoke(app, ["check", str(answers / "S1.yaml"), "--key", str(EXERCISES[0]),
                                 "--key", str(EXERCISES[1]), "--format", "json"])
    data = json.loads(result.stdout)
    # S1's cone is not the file's (R = h = 100 mm, aluminium: 2827.43 g)
    assert data["students"][0]["items"][0]["verdict"] != "correct"


def test_a_variants_file_that_misses_an_exercise_is_a_located_error(setup, tmp_path):
    folder, variants, answers = setup
    broken = tmp_path / "variants.json"
    table = json.loads(variants.read_text(encoding="utf-8"))
    del table["S1"]["u05-e10v"]
    broken.write_text(json.dumps(table), encoding="utf-8")
    result = runner.invoke(app, ["check", str(answers), "--key", str(EXERCISES[0]), "--key", str(EXERCISES[1]),
                                 "--variants", str(broken)])
    assert result.exit_code == 2
    assert "S1: no numbers for exercise u05-e10v" in result.stderr
