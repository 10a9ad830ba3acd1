"""Feedback that names the mistake: wrong answers with a known mistake -> the diagnosis.

Each wrong answer below is the key with one typical slip (the seed's own m_1 omission in
exercise 10, a sign, a factor 2, l_3 for L_3, sine for cosine, the tensor at the centre of
mass for the one asked in a frame, R^T I R for R I R^T...).
"""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.checking.answers import AnswerItem
from robodyn.solvers.checking.check import check_item
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.keys import load_keys
from robodyn.templates.feedback_text import describe

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
DATA = Path(__file__).resolve().parents[1] / "data" / "answers"

m1, m3, g, L3, l3, Ix3, Iy3 = sp.symbols("m1 m3 g L3 l3 Ix3 Iy3", positive=True)
theta2, theta3, d1_ddot = sp.symbols("theta2 theta3 d1_ddot", real=True)

# The seed's printed tau_1: (m2 + m3) d1_ddot ... (the source drops m_1 d1_ddot)
SEED_TAU_1 = r"(m_2 + m_3) \ddot{d}_1 - m_3 (L_3 + l_3) \ddot{\theta}_2 \sin\theta_2 - m_3 (L_3 + l_3) \dot{\theta}_2^2 \cos\theta_2"


@pytest.fixture(scope="module")
def keys():
    return load_keys([EXERCISES / "u05-e10.yaml", DATA / "keys"])


def diagnoses(keys, exercise, item, text):
    result = check_item(keys[exercise], AnswerItem(exercise, item, text))
    assert result.verdict in ("incorrect", "partial"), result
    return result


def test_the_seeds_tau_1_misses_the_term_m1_d1_ddot(keys):
    result = diagnoses(keys, "u05-e10", "tau.1", SEED_TAU_1)
    assert result.diagnoses == (Diagnosis("missing_term", terms=(m1 * d1_ddot,)),)
    assert describe(result.diagnoses[0], "es", joints=result.joints) == "falta el término m₁ d̈₁"
    assert describe(result.diagnoses[0], "en", joints=result.joints) == "the term m₁ d̈₁ is missing"
    assert describe(result.diagnoses[0], "es", "latex") == r"falta el término $m_{1} \ddot{d}_{1}$"


def test_the_wrong_entry_of_a_matrix_is_named(keys):
    seed_M = ("[[m2 + m3, -m3*(L3+l3)*sin(theta2), 0],"
              " [-m3*(L3+l3)*sin(theta2), Ix3*sin(theta3)^2 + Iy3*cos(theta3)^2 + m3*(L3+l3)^2 + Iz2, 0],"
              " [0, 0, Iz3]]")
    result = diagnoses(keys, "u05-e10", "M", seed_M)
    (diagnosis,) = result.diagnoses
    assert diagnosis.kind == "missing_term" and diagnosis.entry == (1, 1) and diagnosis.terms == (m1,)
    assert describe(diagnosis, "es") == "M_{1,1}: falta el término m₁"


@pytest.mark.parametrize("text, kind, data", [
    ("-g m3 (L3 + l3) cos(theta2)", "sign", {}),
    ("2 g m3 (L3 + l3) cos(theta2)", "factor", {"factor": sp.Integer(2)}),
    ("g m3 (L3 + l3) cos(theta2) / 2", "factor", {"factor": sp.Rational(1, 2)}),
    ("g m3 (l3 + l3) cos(theta2)", "swapped_symbols", {"wrong": l3, "right": L3}),
    ("g m3 (L3 + l3) sin(theta2)", "sin_cos_swapped", {"argument": theta2}),
])
def test_whole_expression_slips_in_the_gravity_term(keys, text, kind, data):
    result = diagnoses(keys, "u05-e10", "G.2", text)
    assert result.diagnoses == (Diagnosis(kind, data=data),)


def test_sign_of_one_term(keys):
    # G_2 = g m3 (L3 + l3) c2 written with L3 - l3: only the l3 term has its sign flipped
    result = diagnoses(keys, "u05-e10", "G.2", "g m3 (L3 - l3) cos(theta2)")
    assert result.diagnoses == (Diagnosis("term_sign", terms=(g * l3 * m3 * sp.cos(theta2),)),)
    assert describe(result.diagnoses[0], "es", joints=result.joints) == "signo de m₃ g l₃ c₂"


def test_a_whole_grouped_term_missing_is_shown_factored(keys):
    # tau_1 without the Coriolis-like term m3 (L3 + l3) c2 theta2_dot^2
    result = diagnoses(keys, "u05-e10", "tau.1", "(m1+m2+m3)*d1_ddot - m3*(L3+l3)*theta2_ddot*sin(theta2)")
    (diagnosis,) = result.diagnoses
    assert diagnosis.kind == "missing_term"
    assert describe(diagnosis, "es", joints=result.joints) == "falta el término -m₃ (L₃ + l₃) c₂ θ̇₂²"


def test_an_extra_term(keys):
    result = diagnoses(keys, "u05-e10", "tau.3",
                       "Iz3*theta3_ddot + (Iy3 - Ix3)*theta2_dot^2*sin(theta3)*cos(theta3) + m3*g")
    assert result.diagnoses == (Diagnosis("extra_term", terms=(g * m3,)),)


def test_two_symbols_exchanged(keys):
    result = diagnoses(keys, "u05-e10", "tau.3", "Iz3*theta3_ddot + (Ix3 - Iy3)*theta2_dot^2*sin(theta3)*cos(theta3)")
    (diagnosis,) = result.diagnoses
    assert diagnosis.kind == "exchanged_symbols"
    assert {diagnosis.data["wrong"], diagnosis.data["right"]} == {Ix3, Iy3}


def test_a_trig_identity_does_not_make_spurious_terms(keys):
    # Iz2 forgotten in M_22, written with cos^2 = 1 - sin^2: only Iz2 is reported
    result = diagnoses(keys, "u05-e10", "M.2.2", "Ix3*sin(theta3)^2 + Iy3*(1 - sin(theta3)^2) + m3*(L3+l3)^2")
    assert [d.kind for d in result.diagnoses] == ["missing_term"]
    assert [str(t) for t in result.diagnoses[0].terms] == ["Iz2"]


# --------------------------------------------------------------------------- tensors in frames

CENTRE = "[[m (b^2 + c^2)/12, 0, 0], [0, m (a^2 + c^2)/12, 0], [0, 0, m (a^2 + b^2)/12]]"


def _tensor(keys, which):
    key = keys["t-cuboid"]
    a, b, c, m = (key.symbols[n] for n in "abcm")
    I = key.results["inertia_com"]
    R = sp.Matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    p = sp.Matrix([0, 0, c / 2])
    steiner = m * ((p.T * p)[0, 0] * sp.eye(3) - p * p.T)
    matrix = {"transposed": R.T * I * R + steiner, "no_steiner": R * I * R.T,
              "frame2": key.results["inertia"]["2"]}[which]
    return "[" + ", ".join("[" + ", ".join(str(x) for x in matrix.row(i)) + "]" for i in range(3)) + "]"


def test_the_tensor_at_the_centre_of_mass_where_a_frame_was_asked(keys):
    result = diagnoses(keys, "t-cuboid", "inertia.1", CENTRE)
    assert result.diagnoses == (Diagnosis("com_tensor", data={"frame": "1"}),)
    assert "centro de masa" in describe(result.diagnoses[0], "es")


def test_the_tensor_of_another_frame(keys):
    result = diagnoses(keys, "t-cuboid", "inertia.1", _tensor(keys, "frame2"))
    assert result.diagnoses == (Diagnosis("wrong_frame", data={"frame": "1", "other": "2"}),)
    assert describe(result.diagnoses[0], "en") == "this is the tensor in frame {2}; frame {1} was asked"


def test_rt_i_r_instead_of_r_i_rt(keys):
    result = diagnoses(keys, "t-cuboid", "inertia.1", _tensor(keys, "transposed"))
    assert result.diagnoses == (Diagnosis("rotation_transposed", data={"frame": "1"}),)


def test_rotation_without_steiner(keys):
    result = diagnoses(keys, "t-cuboid", "inertia.1", _tensor(keys, "no_steiner"))
    assert result.diagnoses == (Diagnosis("no_steiner", data={"frame": "1"}),)


# --------------------------------------------------------------------------- numbers and notation

def test_a_numeric_answer_off_by_a_power_of_ten_suggests_the_units():
    keys = load_keys([EXERCISES / "u05-e09.yaml"])
    result = check_item(keys["u05-e09"], AnswerItem("u05-e09", "numeric.mass", "2.82743"))
    assert result.diagnoses == (Diagnosis("power_of_ten", data={"exponent": -3}),)
