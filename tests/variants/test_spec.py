"""The variants: and constraints: blocks of an exercise file: parsed with units, and every
mistake reported where it is (file, line, key), as `robodyn validate` shows it."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.loader import load_exercise

ROOT = Path(__file__).resolve().parents[2]
VARIANTS = ROOT / "exercises" / "variants"

CONE = """\
id: cone
kind: body
statement: "A cone of radius {{R}} and height {{h}}."
body:
  shape: cone
  dimensions: {{radius: R, height: h}}
  mass: m
  density: rho
values: {{R: 100 mm, h: 100 mm, rho: 2700 kg/m^3}}
units: {{length: mm, mass: g}}
{extra}
"""


def write(tmp_path: Path, extra: str, template: str = CONE) -> Path:
    path = tmp_path / "exercise.yaml"
    path.write_text(template.format(extra=extra), encoding="utf-8")
    return path


def located(tmp_path: Path, extra: str, template: str = CONE) -> ExerciseError:
    with pytest.raises(ExerciseError) as caught:
        load_exercise(write(tmp_path, extra, template))
    return caught.value


def test_a_range_and_a_list_are_read_exactly_with_their_units():
    exercise = load_exercise(VARIANTS / "u05-e09-variants.yaml")
    spec = exercise.variants
    assert spec.names == ("R", "h", "rho")
    radius = spec.parameter("R").choices
    assert [c.text for c in radius] == [f"{v} mm" for v in range(80, 125, 5)]
    assert radius[3].si == sp.Rational(95, 1000)            # exact, SI
    assert [c.text for c in spec.parameter("rho").choices] == ["2700 kg/m^3", "7850 kg/m^3", "8960 kg/m^3"]
    assert [c.text for c in spec.constraints] == ["R < h"]


def test_a_decimal_step_gives_exact_values(tmp_path):
    exercise = load_exercise(write(tmp_path, "variants:\n  R: {from: 0.08 m, to: 0.1 m, step: 0.005 m}"))
    assert exercise.variants.parameter("R").choices[-1].si == sp.Rational(1, 10)
    assert [c.text for c in exercise.variants.parameter("R").choices] == \
        ["0.08 m", "0.085 m", "0.09 m", "0.095 m", "0.1 m"]


def test_a_variant_free_exercise_has_no_spec():
    assert load_exercise(ROOT / "exercises" / "unidad05" / "u05-e09.yaml").variants is None


@pytest.mark.parametrize("extra, key, words", [
    ("variants:\n  r: [1 mm]", "variants.r", "no parameter 'r'"),
    ("variants:\n  m: {from: 80 mm, to: 120 mm, step: 5 mm}", "variants.m", "m is a mass, but 80 mm is a length"),
    ("variants:\n  R: {from: 80 mm, to: 120 mm, step: 0 mm}", "variants.R.step", "the step must be positive"),
    ("variants:\n  R: {from: 80 mm, to: 120 mm, step: -5 mm}", "variants.R.step", "the step must be positive"),
    ("variants:\n  R: {from: 120 mm, to: 80 mm, step: 5 mm}", "variants.R", "the range is empty"),
    ("variants:\n  R: []", "variants.R", "the list of values is empty"),
    ("variants:\n  R: {from: 80 mm, to: 2 kg, step: 5 mm}", "variants.R.to", "same kind"),
    ("variants:\n  R: [80 mm, 2 kg]", "variants.R[2]", "same kind"),
    ("variants:\n  R: [0 mm, 80 mm]", "variants.R[1]", "not positive"),
    ("variants:\n  R: [80 mm, 90 mm]\n  h: [50 mm, 60 mm]\nconstraints: [\"R < h\"]", "constraints",
     "no combination"),
    ("variants:\n  R: [80 mm]\nconstraints: [\"R < k\"]", "constraints[1]", "unknown symbol 'k'"),
    ("variants:\n  R: [80 mm]\nconstraints: [\"R\"]", "constraints[1]", "one comparison"),
    ("constraints: [\"R < h\"]", "constraints", "need a variants block"),
    ("variants:\n  R: {from: 80 mm, to: 120 mm}", "variants.R", "missing key 'step'"),
])
def test_bad_variants_are_located(tmp_path, extra, key, words):
    error = located(tmp_path, extra)
    assert error.key == key
    assert words in error.message
    assert error.file.endswith("exercise.yaml") and error.line is not None


TUBE = """\
id: tube
kind: body
statement: "A tube."
body:
  shape: tube
  dimensions: {{inner_radius: a, outer_radius: b, height: h}}
  mass: m
values: {{a: 20 mm, b: 40 mm, h: 100 mm, m: 1 kg}}
{extra}
"""


def test_a_value_that_makes_the_body_unphysical_is_reported_at_its_variant(tmp_path):
    # an inner radius of 50 mm with the outer one at 40 mm: the tube has no wall
    error = located(tmp_path, "variants:\n  a: [10 mm, 50 mm]", TUBE)
    assert error.key == "variants.a[2]"
    assert "unphysical" in error.message and "wall" in error.message


def test_constraints_keep_a_tube_physical(tmp_path):
    # the same values are fine once inner < outer is a constraint: only physical combinations are drawn
    extra = "variants:\n  a: [10 mm, 50 mm]\n  b: [40 mm, 60 mm]\nconstraints: [\"a < b\"]"
    exercise = load_exercise(write(tmp_path, extra, TUBE))
    assert exercise.variants.names == ("a", "b")


def test_robot_variants_check_their_kind():
    exercise = load_exercise(VARIANTS / "u05-e10-variants.yaml")
    assert exercise.variants.names == ("m1", "m2", "m3", "L3", "l3")
    assert exercise.variants.parameter("L3").choices[0].si == sp.Rational(1, 5)


def test_robot_length_given_in_kilograms_is_refused(tmp_path):
    text = (VARIANTS / "u05-e10-variants.yaml").read_text(encoding="utf-8")
    text = text.replace("L3: {from: 200 mm, to: 400 mm, step: 25 mm}", "L3: [1 kg, 2 kg]")
    path = tmp_path / "robot.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ExerciseError) as caught:
        load_exercise(path)
    assert caught.value.key == "variants.L3" and "is a length" in caught.value.message


def test_validate_reports_a_bad_variant_with_exit_code_2(tmp_path):
    from typer.testing import CliRunner
    from robodyn.cli.main import app
    path = write(tmp_path, "variants:\n  R: {from: 120 mm, to: 80 mm, step: 5 mm}")
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 2
    assert "exercise.yaml:12: variants.R: the range is empty" in result.output
    assert "Traceback" not in result.output
