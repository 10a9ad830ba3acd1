"""Follow-through: a wrong answer that is right for the student's own earlier answers.

The recomputations are checked against hand-derived values (the cone of the seed's
exercise 9: I_O = m(2h² + 3R²)/20 about the base, c = (0, 0, h/4); the PRR arm of
exercise 10), never against robodyn's own formulas."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from robodyn.solvers.checking.answers import AnswerItem, StudentAnswers
from robodyn.solvers.checking.check import check_student
from robodyn.solvers.checking.keys import load_keys
from robodyn.solvers.errors import ExerciseError

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"

I_COM = "[[3*m*(h**2 + 4*R**2)/80, 0, 0], [0, 3*m*(h**2 + 4*R**2)/80, 0], [0, 0, 3*m*R**2/10]]"


def grade(keys, exercise, answers: dict[str, str]):
    items = tuple(AnswerItem(exercise, item, text, line) for line, (item, text) in enumerate(answers.items(), 1))
    result, errors = check_student(StudentAnswers("S1", "Ana", "s1.yaml", items), keys)
    assert errors == []
    return {item.item: item for item in result.items}


def test_steiner_with_the_students_own_wrong_centre_of_mass_earns_full_follow_through(unit_keys):
    found = grade(unit_keys, "u05-e09", {
        "center_of_mass.3": "h/3",
        "inertia_com": I_COM,
        # I^1 = I_C + m S((0, 0, h/3)): Steiner applied right, with the wrong z_C
        "inertia.1.1.1": "3*m*(h**2 + 4*R**2)/80 + m*h**2/9",
        "inertia.1.3.3": "3*m*R**2/10",
    })
    com, tensor = found["center_of_mass.3"], found["inertia.1.1.1"]
    assert (com.verdict, com.score, com.departs) == ("incorrect", 0, "center_of_mass.3")
    assert (tensor.verdict, tensor.score) == ("follow_through", 1)
    assert tensor.consistent_with == (("center_of_mass.3", "h/3"),)
    assert tensor.departs == "center_of_mass.3"
    assert found["inertia.1.3.3"].verdict == "correct" and found["inertia.1.3.3"].departs is None


def test_the_tensor_at_the_centre_follows_from_the_students_centre_of_mass(unit_keys):
    # I_C = I_O - m S(c) with the student's c = (0, 0, h/3): I_xx = m(2h² + 3R²)/20 - m h²/9
    found = grade(unit_keys, "u05-e09", {"center_of_mass": "[0, 0, h/3]",
                                         "inertia_com.1.1": "m*(2*h**2 + 3*R**2)/20 - m*h**2/9",
                                         "inertia_com.2.2": "m*(2*h**2 + 3*R**2)/20 - m*h**2/8"})
    assert found["inertia_com.1.1"].verdict == "follow_through"
    assert found["inertia_com.1.1"].consistent_with == (("center_of_mass", "[0, 0, h/3]"),)
    # not what their c gives either: its own term credit, no follow-through
    assert found["inertia_com.2.2"].verdict == "partial" and found["inertia_com.2.2"].consistent_with == ()


def test_an_unanswered_middle_result_is_recomputed_from_the_students_earlier_one(unit_keys):
    # no inertia_com answered: it is I_O - m S(c_s), and I^1 = that + m S(c_s) = I_O, right
    found = grade(unit_keys, "u05-e09", {"center_of_mass.3": "h/3",
                                         "inertia.1.1.1": "m*(2*h**2 + 3*R**2)/20"})
    assert found["inertia.1.1.1"].verdict == "correct"


def test_tau_follows_from_the_students_own_M_and_C_follows_from_M(unit_keys):
    # M_22 with an extra constant m3 L3² (so Christoffel's C is unchanged): the student's
    # τ₂ = τ₂ + m3 L3² θ̈₂ is consistent with their M; C_22 from their M is the key's
    key = unit_keys["u05-e10"]
    M22, tau2 = key.results["M"][1, 1], key.results["tau"][1]
    found = grade(unit_keys, "u05-e10", {
        "M.2.2": f"{M22} + m3*L3**2",
        "tau.2": f"{tau2} + m3*L3**2*theta2_ddot",
        "tau.3": f"{key.results['tau'][2]} + m3*L3**2*theta2_ddot",   # row 3 does not use M_22
        "tau.1": f"{key.results['tau'][0]}",
    })
    assert (found["tau.2"].verdict, found["tau.2"].consistent_with) == ("follow_through", (("M.2.2", f"{M22} + m3*L3**2"),))
    assert found["tau.3"].verdict == "partial" and found["tau.3"].consistent_with == ()
    assert found["tau.1"].verdict == "correct"
    assert found["tau.2"].departs == "M.2.2"


def test_the_whole_tau_follows_from_the_students_gravity_vector(unit_keys):
    key = unit_keys["u05-e10"]
    wrong_G = "[0, 0, 0]"
    tau = key.results["tau"] - key.results["G"]
    found = grade(unit_keys, "u05-e10", {"G": wrong_G, "tau": str(list(tau))})
    assert found["G"].verdict in ("incorrect", "partial")
    assert found["tau"].verdict == "follow_through" and found["tau"].departs == "G"


def test_a_wrong_answer_not_consistent_with_anything_stays_wrong(unit_keys):
    found = grade(unit_keys, "u05-e09", {"center_of_mass.3": "h/3", "inertia_com": I_COM,
                                         "inertia.1.1.1": "m*h**2"})
    assert found["inertia.1.1.1"].verdict == "incorrect"
    assert found["inertia.1.1.1"].consistent_with == ()
    assert found["inertia.1.1.1"].departs == "center_of_mass.3"


def test_nothing_wrong_earlier_means_the_item_itself_departs(unit_keys):
    found = grade(unit_keys, "u05-e09", {"center_of_mass.3": "h/4", "inertia.1.1.1": "m*h**2"})
    assert found["inertia.1.1.1"].verdict == "incorrect"
    assert found["inertia.1.1.1"].departs == "inertia.1.1.1"


def _exercise_copy(tmp_path, name: str, extra: str) -> Path:
    path = tmp_path / name
    shutil.copy(EXERCISES / name, path)
    with path.open("a", encoding="utf-8") as handle:
        handle.write("\n" + extra + "\n")
    return path


@pytest.mark.parametrize("extra, verdict, score", [
    ("follow_through: 0.5", "follow_through", 0.5),
    ("follow_through: 0", "incorrect", 0),
    ("depends: {inertia: [center_of_mass]}", "incorrect", 0),      # I_C no longer carried: I^1 uses the key's I_C
    ("depends: {inertia: [center_of_mass, inertia_com]}", "follow_through", 1),
])
def test_follow_through_credit_and_chain_are_set_per_exercise(tmp_path, extra, verdict, score):
    keys = load_keys([_exercise_copy(tmp_path, "u05-e09.yaml", extra)])
    found = grade(keys, "u05-e09", {"center_of_mass.3": "h/3", "inertia_com.1.1": "0",
                                    "inertia.1.1.1": "m*h**2/9"})
    # I_C's (1,1) written 0 and z_C = h/3: Steiner gives I^1_11 = 0 + m (h/3)²
    assert (found["inertia.1.1.1"].verdict, found["inertia.1.1.1"].score) == (verdict, score)


@pytest.mark.parametrize("extra, words", [
    ("follow_through: 1.5", "not a fraction between 0 and 1"),
    ("depends: {tau: [M]}", "depends.tau: unknown key"),          # a body has no tau
    ("depends: {inertia: [tau]}", "inertia cannot be recomputed from 'tau'"),
    ("depends: [inertia]", "expected a mapping"),
])
def test_a_bad_grading_policy_is_a_located_error(tmp_path, extra, words):
    with pytest.raises(ExerciseError) as caught:
        load_keys([_exercise_copy(tmp_path, "u05-e09.yaml", extra)])
    assert words in str(caught.value) and caught.value.line is not None


def test_numbers_follow_from_the_students_own_formula(unit_keys):
    # the cone of exercise 9: R = h = 100 mm, ρ = 2700 kg/m³. With their mass πR²hρ/4 the
    # number is π·0.1²·0.1·2700/4 kg = 2120.6 g; with z_C = h/3 it is 33.33 mm
    found = grade(unit_keys, "u05-e09", {"mass": "pi*R**2*h*rho/4", "numeric.mass": "2120.6 g",
                                         "center_of_mass.3": "h/3", "numeric.center_of_mass.3": "33.33",
                                         "numeric.center_of_mass.1": "7"})
    assert (found["numeric.mass"].verdict, found["numeric.mass"].consistent_with) == (
        "follow_through", (("mass", "pi*R**2*h*rho/4"),))
    assert found["numeric.center_of_mass.3"].verdict == "follow_through"
    assert found["numeric.center_of_mass.3"].departs == "center_of_mass.3"
    assert found["numeric.center_of_mass.1"].verdict == "incorrect"


PLANAR_2R = """id: rr
kind: robot
statement: "A planar 2R arm."
robot:
  convention: modified
  angles: degrees
  gravity: [0, -g, 0]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: 0, d: 0, mass: m1, com: [l1, 0, 0], inertia: [I1, I1, I1]}
    - {joint: revolute, q: theta2, alpha: 0, a: L1, d: 0, mass: m2, com: [l2, 0, 0], inertia: [I2, I2, I2]}
%s
method: euler-lagrange
want: [energies, dynamics, matrices]
"""


@pytest.mark.parametrize("wrench, verdict", [("", "follow_through"),
                                             ("  tool_wrench: {f: [0, fy, 0]}", "follow_through")])
def test_gravity_follows_from_the_potential_energy_also_with_a_tool_wrench(tmp_path, wrench, verdict):
    # U = g (m1 l1 s1 + m2 (L1 s1 + l2 s12)); written with l2 for L1 in the second term, the
    # student's G₁ = g (m1 l1 + m2 l2) c1 + g m2 l2 c12 follows from their U. A tool force
    # is its own term (tool_wrench_torque), not part of G, so G stays ∂U/∂q.
    path = tmp_path / "rr.yaml"
    path.write_text(PLANAR_2R % wrench, encoding="utf-8")
    keys = load_keys([path])
    found = grade(keys, "rr", {
        "potential_energy": "g*(m1*l1*sin(theta1) + m2*(l2*sin(theta1) + l2*sin(theta1 + theta2)))",
        "G.1": "g*(m1*l1 + m2*l2)*cos(theta1) + g*m2*l2*cos(theta1 + theta2)",
    })
    assert found["potential_energy"].verdict == "partial"    # 2 of 3 terms
    assert found["G.1"].verdict == verdict


def test_an_unanswered_middle_result_found_another_way_is_the_keys(unit_keys):
    # I^1 = I_C + m S((0, 0, h/3)) with I_C found by integration at the centre (not answered):
    # the chain through the student's own I_C does not give it, the key's I_C does
    found = grade(unit_keys, "u05-e09", {"center_of_mass.3": "h/3",
                                         "inertia.1.1.1": "3*m*(h**2 + 4*R**2)/80 + m*h**2/9",
                                         "numeric.inertia.1.1.1": "7068583.47"})
    assert found["inertia.1.1.1"].verdict == "follow_through"
    # the numbers of the key's own I^1 are right as they stand
    assert found["numeric.inertia.1.1.1"].verdict == "correct"


DATA = Path(__file__).resolve().parents[1] / "data" / "robots"


@pytest.mark.parametrize("name", ["rrr-standard-tool", "rr-drive"])
def test_tau_follows_from_a_wrong_G_with_the_keys_wrench_motor_and_friction_terms(name):
    # tau = M qdd + C qd + G + J_e^T w + M_motor qdd + friction: the extra terms are the key's,
    # so a student whose G lacks a term and whose tau is consistent with it earns follow-through.
    keys = load_keys([DATA / f"{name}.yaml"])
    key_id = next(iter(keys))
    key = keys[key_id]
    wrong_G = key.results["G"].applyfunc(lambda e: 2 * e)
    tau = key.results["tau"] + key.results["G"]
    found = grade(keys, key_id, {"G": str(list(wrong_G)), "tau": str(list(tau))})
    assert found["tau"].verdict == "follow_through" and found["tau"].departs == "G"
    assert found["G"].verdict in ("incorrect", "partial")
