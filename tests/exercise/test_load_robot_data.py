"""A robot link's physical data and a robot's numbers: what loads, what is refused, where."""

from __future__ import annotations

import subprocess
import sys

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.link_data import is_physical_inertia
from robodyn.solvers.exercise.loader import load_exercise

ARM = """\
id: arm
kind: robot
statement: "An arm"
robot:
  convention: standard
  gravity: [0, -g, 0]
  links:
    - {joint: revolute, q: q1, a: L1, mass: MASS1, com: [-l1, 0, 0], inertia: INERTIA1}
    - {joint: prismatic, q: d2, alpha: 90, mass: m2, com: [0, 0, 0], inertia: [Ix2, Iy2, Iz2]EXTRA}
want: [dynamics, matrices]
"""


def arm(mass1="m1", inertia1="[0, 0, I1]", extra="", tail=""):
    return (ARM.replace("MASS1", mass1).replace("INERTIA1", inertia1).replace("EXTRA", extra)
            + tail)


def load(tmp_path, text):
    path = tmp_path / "arm.yaml"
    path.write_text(text, encoding="utf-8")
    return load_exercise(path)


def refusal(tmp_path, text) -> ExerciseError:
    with pytest.raises(ExerciseError) as info:
        load(tmp_path, text)
    return info.value


@pytest.mark.parametrize("mass", ["-2", "0", "-m1"])
def test_a_link_mass_must_be_positive(tmp_path, mass):
    error = refusal(tmp_path, arm(mass1=mass))
    assert (error.key, error.line) == ("robot.links[1].mass", 8)
    assert "must be positive" in error.message and error.file.endswith("arm.yaml")


def test_three_zeros_are_refused_and_a_point_mass_says_inertia_0(tmp_path):
    error = refusal(tmp_path, arm(inertia1="[0, 0, 0]"))
    assert error.key == "robot.links[1].inertia" and "inertia: 0" in error.message
    assert "inertia: 0" in error.hint
    error = refusal(tmp_path, arm(inertia1="[[0, 0, 0], [0, 0, 0], [0, 0, 0]]"))
    assert "inertia: 0" in error.message
    link = load(tmp_path, arm(inertia1="0")).problem.robot.links[0]
    assert link.inertia == sp.zeros(3)


@pytest.mark.parametrize("inertia, words", [
    ("[1, 1, 3]", "triangle"),                         # 1 + 1 < 3
    ("[-1, 2, 2]", "must not be negative"),
    ("[[1, 2, 0], [2, 1, 0], [0, 0, 1]]", "semi-definite"),   # eigenvalues -1, 3, 1
    ("[[2, 0, 0], [0, 2, 0], [0, 0, 5]]", "triangle"),
    ("[1, 1, 1, 0.9, 0.9, 0.9]", "not physical"),       # eigenvalues 2.8, 0.1, 0.1
])
def test_a_numeric_inertia_must_be_physical(tmp_path, inertia, words):
    error = refusal(tmp_path, arm(inertia1=inertia))
    assert error.key == "robot.links[1].inertia" and error.line == 8
    assert words in error.message


def test_physical_inertias_load_and_symbols_pass():
    assert is_physical_inertia(sp.diag(1, 1, 2))              # a thin disc: equality
    assert is_physical_inertia(sp.Matrix([[2, -1, 0], [-1, 2, 0], [0, 0, 3]]))
    assert not is_physical_inertia(sp.diag(1, 1, 3))
    assert not is_physical_inertia(sp.Matrix([[1, 2, 0], [2, 1, 0], [0, 0, 1]]))


def test_planar_inertias_with_names_still_load(tmp_path):
    assert load(tmp_path, arm()).problem.robot.links[0].inertia[2, 2].name == "I1"


def test_values_take_units_and_become_exact_si(tmp_path):
    problem = load(tmp_path, arm(tail="values: {L1: 300 mm, m1: 2 kg, Ix2: 50 g*cm^2, "
                                      "g: 9.81 m/s^2, l1: 0.15}\n")).problem
    values = {s.name: v for s, v in problem.values.items()}
    assert values == {"L1": sp.Rational(3, 10), "m1": 2, "Ix2": sp.Rational(5, 10**6),
                      "g": sp.Rational(981, 100), "l1": sp.Rational(3, 20)}


def test_a_value_with_an_unknown_unit_is_located(tmp_path):
    error = refusal(tmp_path, arm(tail="values: {L1: 3 cmm}\n"))
    assert error.key == "values.L1" and "unknown unit" in error.message


def test_a_state_reads_angles_lengths_and_rates(tmp_path):
    values = ("values: {L1: 1, l1: 0.5, m1: 2, I1: 0.1, m2: 1, Ix2: 0.1, Iy2: 0.1, Iz2: 0.1, "
              "g: 9.81}\n")
    state = "state: {q: [30 deg, 150 mm], qd: [1 rad/s, 0.2 m/s], qdd: [90 deg/s^2, 0.5]}\n"
    problem = load(tmp_path, arm(tail=values + state)).problem
    assert problem.state.q == (sp.pi / 6, sp.Rational(3, 20))
    assert problem.state.qd == (1, sp.Rational(1, 5))
    assert problem.state.qdd == (sp.pi / 2, sp.Rational(1, 2))
    only_q = load(tmp_path, arm(tail=values + "state: {q: [0.5, 0.1]}\n")).problem.state
    assert only_q.qd == (0, 0) and only_q.qdd == (0, 0)


@pytest.mark.parametrize("state, key, words", [
    ("state: {q: [30 mm, 0.1]}", "state.q[1]", "revolute"),
    ("state: {q: [0.1, 30 deg]}", "state.q[2]", "prismatic"),
    ("state: {q: [0.1, 0.1], qd: [1 rad, 0]}", "state.qd[1]", "deg/s"),
    ("state: {q: [0.1]}", "state.q", "expected 2 entries"),
])
def test_a_state_entry_in_the_wrong_unit_is_located(tmp_path, state, key, words):
    values = ("values: {L1: 1, l1: 0.5, m1: 2, I1: 0.1, m2: 1, Ix2: 0.1, Iy2: 0.1, Iz2: 0.1, "
              "g: 9.81}\n")
    error = refusal(tmp_path, arm(tail=values + state + "\n"))
    assert error.key == key and words in error.message


def test_a_state_needs_every_value(tmp_path):
    error = refusal(tmp_path, arm(tail="values: {L1: 1}\nstate: {q: [0, 0]}\n"))
    assert error.key == "state" and "missing: I1, Ix2, Iy2, Iz2, g, l1, m1, m2" in error.message


def test_friction_and_motor_load_and_their_names_are_positive(tmp_path):
    extra = ", friction: {viscous: b2, coulomb: fc2}, motor: {inertia: Im2, ratio: n2}"
    link = load(tmp_path, arm(extra=extra)).problem.robot.links[1]
    assert link.friction.viscous.is_positive and link.friction.coulomb.is_positive
    assert link.motor.inertia.is_positive and link.motor.ratio.name == "n2"
    direct = load(tmp_path, arm(extra=", motor: {inertia: 0.001}")).problem.robot.links[1].motor
    assert direct.ratio == 1


@pytest.mark.parametrize("extra, key, words", [
    (", friction: {viscous: -1}", "robot.links[2].friction.viscous", "must not be negative"),
    (", friction: {}", "robot.links[2].friction", "viscous and/or coulomb"),
    (", friction: {dry: 1}", "robot.links[2].friction.dry", "unknown key"),
    (", motor: {inertia: 0.001, ratio: 0}", "robot.links[2].motor.ratio", "cannot be 0"),
    (", motor: {ratio: 10}", "robot.links[2].motor", "missing key 'inertia'"),
])
def test_bad_drive_data_is_located(tmp_path, extra, key, words):
    error = refusal(tmp_path, arm(extra=extra))
    assert error.key == key and words in error.message


def test_validate_exits_2_with_file_line_and_key(tmp_path):
    path = tmp_path / "arm.yaml"
    path.write_text(arm(mass1="-2"), encoding="utf-8")
    run = subprocess.run([sys.executable, "-c", "from robodyn.cli.main import app; app()", "validate", str(path)],
                         capture_output=True, text=True)
    assert run.returncode == 2
    assert "arm.yaml:8: robot.links[1].mass: a link's mass must be positive" in run.stderr
