"""A body's values: exact, with units, finite and bounded (issue 10), each refusal located."""

import textwrap

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError, ExpressionError
from robodyn.solvers.exercise import load_exercise
from robodyn.solvers.expressions.numbers import MAX_MAGNITUDE, out_of_range
from robodyn.solvers.expressions.units import MAX_UNIT_EXPONENT, parse_quantity, parse_unit

SPHERE = """\
id: s
kind: body
statement: s
body: {shape: sphere, dimensions: {radius: R}, mass: m}
"""

ARM = """\
id: arm
kind: robot
statement: s
robot:
  links:
    - {joint: revolute, a: L1}
want: [kinematics]
"""


def load(tmp_path, text):
    path = tmp_path / "e.yaml"
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return load_exercise(path)


def refusal(tmp_path, text) -> ExerciseError:
    with pytest.raises(ExerciseError) as info:
        load(tmp_path, text)
    assert info.value.file == str(tmp_path / "e.yaml")
    return info.value


def test_values_at_the_limit_load_exactly(tmp_path):
    values = load(tmp_path, SPHERE + "values: {R: 1e37 km, m: 1e40}\n").problem.values
    assert {s.name: q.si for s, q in values.items()} == {"R": MAX_MAGNITUDE, "m": MAX_MAGNITUDE}


@pytest.mark.parametrize("value,words", [
    ("1e80 km", "1e80 km is larger than 1e40 (in SI units)"),
    ("1e41", "1e41 is larger than 1e40"),
    ("-2e40 m", "larger than 1e40"),
    ("1e99999999 mm", "larger than 1e40"),
    ("1e-99999999", "too many digits"),
    ("1 m^99", "the power 99 of m is larger than 9"),
    ("1 m^12345678901234567890", "larger than 9"),
])
def test_values_out_of_range_are_located(tmp_path, value, words):
    error = refusal(tmp_path, SPHERE + f"values: {{R: {value}}}\n")
    assert error.key == "values.R" and error.line == 5 and words in error.message


@pytest.mark.parametrize("value", [".nan", ".inf", "-.inf"])
def test_yaml_non_finite_numbers_are_not_symbols(tmp_path, value):
    error = refusal(tmp_path, SPHERE.replace("radius: R", f"radius: {value}"))
    assert error.key == "body.dimensions.radius" and error.line == 4 and "not finite" in error.message


def test_formulas_with_numbers_beyond_the_limit(tmp_path):
    error = refusal(tmp_path, SPHERE.replace("mass: m", "mass: 1e400*m"))
    assert error.key == "body.mass" and "out of range" in error.message
    error = refusal(tmp_path, ARM + "values: {L1: 1e400}\n")
    assert error.key == "values.L1" and error.line == 8 and "out of range" in error.message
    assert load(tmp_path, ARM + "values: {L1: 1e-400}\n").problem.values


def test_out_of_range_and_units_directly():
    assert out_of_range(sp.Symbol("x") * 10**40) is None
    assert out_of_range(sp.Symbol("x") - 10**41) == -10**41
    assert out_of_range(sp.ImmutableMatrix([1, sp.oo])) == sp.oo
    assert out_of_range(sp.nan) is sp.nan
    assert parse_unit(f"m^{MAX_UNIT_EXPONENT}") == (1, (0, MAX_UNIT_EXPONENT))
    with pytest.raises(ExpressionError):
        parse_unit(f"m^-{MAX_UNIT_EXPONENT + 1}")
    assert parse_quantity("2.5e3 mm") == (2500, "mm", sp.Rational(5, 2))
    assert parse_quantity("-3e-2") == (sp.Rational(-3, 100), "", sp.Rational(-3, 100))


@pytest.mark.parametrize("value", ["-2", "0", "-0.5 mm"])
def test_a_body_size_that_is_not_positive_is_physical_nonsense(tmp_path, value):
    path = tmp_path / "cyl.yaml"
    path.write_text(textwrap.dedent(f"""\
        id: cyl
        kind: body
        title: t
        statement: s
        body:
          shape: cylinder
          dimensions: {{radius: R, height: h}}
          density: rho
        values: {{R: 1, h: {value}, rho: 1000}}
        """), encoding="utf-8")
    with pytest.raises(ExerciseError) as caught:
        load_exercise(path)
    assert caught.value.key == "values.h" and caught.value.line == 9
    assert "not positive" in caught.value.message


def test_a_negative_robot_mass_is_refused_and_zero_is_kept(tmp_path):
    robot = textwrap.dedent("""\
        id: r1
        kind: robot
        title: t
        statement: s
        robot:
          convention: modified
          gravity: [0, 0, -g]
          links:
            - {joint: revolute, q: theta1, a: 0, mass: m1, com: [l1, 0, 0], inertia: [I1, I1, I1]}
        values: {m1: MASS, l1: 0.5, g: 9.81, I1: 0.1}
        """)
    path = tmp_path / "r1.yaml"
    path.write_text(robot.replace("MASS", "-2"), encoding="utf-8")
    with pytest.raises(ExerciseError) as caught:
        load_exercise(path)
    assert caught.value.key == "values.m1" and "negative" in caught.value.message
    path.write_text(robot.replace("MASS", "0"), encoding="utf-8")
    assert load_exercise(path).problem.values[sp.Symbol("m1", positive=True)] == 0
