"""The ``units:`` reader: bodies and robots, every kind, located refusals."""

import json
import textwrap

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise import load_exercise
from robodyn.solvers.expressions.units import unit_dimension, unit_factor, unit_of
from robodyn.solvers.serialize import solution_to_data
from robodyn.solvers.solve import solve

BODY = """\
id: b
kind: body
statement: s
body: {shape: sphere, dimensions: {radius: R}, mass: m}
frames: {"1": {origin: [0, 0, 0]}}
values: {R: 100 mm, m: 2 kg}
UNITS
"""

ROBOT = """\
id: r
kind: robot
statement: s
robot:
  convention: standard
  angles: degrees
  gravity: [0, -g, 0]
  links:
    - {joint: revolute, q: q1, a: L1, mass: m1, com: [-l1, 0, 0], inertia: [0, 0, I1]}
    - {joint: prismatic, q: q2, alpha: 90, mass: m2, com: [0, 0, 0], inertia: [0, 0, I2]}
want: [dynamics, matrices]
values: {L1: 1, l1: 0.5, m1: 2, m2: 1, I1: 0.1, I2: 0.05, g: 9.81}
UNITS
"""


def load(tmp_path, text, units):
    path = tmp_path / "e.yaml"
    path.write_text(textwrap.dedent(text).replace("UNITS", units), encoding="utf-8")
    return load_exercise(path)


def test_units_of_every_kind_and_their_defaults():
    assert unit_dimension("N*m") == (1, (1, 2, -2, 0))
    assert unit_dimension("deg")[0] == sp.pi / 180
    assert unit_of("inertia", {"mass": "g", "length": "cm"}) == "g*cm^2"
    assert unit_of("inertia", {"inertia": "kg*mm^2", "mass": "g"}) == "kg*mm^2"
    assert unit_of("torque", {"length": "mm"}) == "N*m"      # torque defaults to N·m
    assert unit_of("mass_length_rate", {}) == "kg*m/s"
    assert unit_factor("torque", {"torque": "N*mm"}) == sp.Rational(1, 1000)


def test_a_body_inertia_unit_is_used_for_its_tensors(tmp_path):
    solution = solve(load(tmp_path, BODY, "units: {mass: g, inertia: kg*mm^2}"))
    data = solution_to_data(solution)
    assert data["numeric"]["mass"] == 2000.0
    # 2/5 m R^2 = 0.008 kg m^2 = 8000 kg mm^2
    assert data["numeric"]["inertia"]["1"][0][0] == pytest.approx(8000.0, rel=1e-15)
    assert data["numeric_units"]["mass"] == "g"
    assert data["numeric_units"]["inertia"] == "kg*mm^2"


@pytest.mark.parametrize("units, key, words", [
    ("units: {inertia: kg*m}", "units.inertia", "not a unit of inertia"),
    ("units: {torque: N}", "units.torque", "unknown key"),          # bodies have no torque
    ("units: {mass: furlong}", "units.mass", "unknown unit"),
])
def test_body_units_are_refused_where_they_are_wrong(tmp_path, units, key, words):
    with pytest.raises(ExerciseError) as caught:
        load(tmp_path, BODY, units)
    assert caught.value.line == 7 and words in caught.value.message
    assert caught.value.key.startswith("units")


def test_robot_units_label_each_entry_by_joint_type_and_convert(tmp_path):
    exercise = load(tmp_path, ROBOT, "units: {length: mm, torque: N*mm, angle: deg}")
    assert dict(exercise.problem.units) == {"length": "mm", "torque": "N*mm", "angle": "deg"}
    data = json.loads(json.dumps(solution_to_data(solve(exercise))))
    units = data["numeric_units"]
    assert units["tau"] == ["N*mm", "N"] and units["G"] == ["N*mm", "N"]
    assert units["M"] == [["kg*mm^2", "kg*mm"], ["kg*mm", "kg"]]
    assert units["C"][0] == ["kg*mm^2/s", "kg*mm/s"]
    # M11 = I1 + m1 (L1 - l1)^2 + m2 L1^2 = 0.1 + 0.5 + 1 = 1.6 kg m^2 = 1.6e6 kg mm^2
    assert data["numeric"]["M"][0][0] == pytest.approx(1.6e6, rel=1e-15)
    assert data["numeric"]["M"][1][1] == 1.0


def test_a_robot_angle_unit_must_be_an_angle(tmp_path):
    with pytest.raises(ExerciseError) as caught:
        load(tmp_path, ROBOT, "units: {angle: s}")
    assert caught.value.key == "units.angle" and "not a unit of angle" in caught.value.message


def test_a_numeric_matrix_is_never_numbers_and_strings_mixed(tmp_path):
    data = solution_to_data(solve(load(tmp_path, ROBOT, "")))
    for key in ("tau", "G"):
        kinds = {type(entry) for entry in data["numeric"][key]}
        assert len(kinds) == 1, (key, data["numeric"][key])
    assert all(isinstance(e, float) for row in data["numeric"]["M"] for e in row)
