"""Equivalence, verdicts and scores of `robodyn check`, against the seed's exercises.

The keys are robodyn's own solutions of the seed's exercises 9 (cone) and 10 (PRR robot),
whose closed forms are in the source document; the answers are written the many ways a
student writes the same result, and a few hostile ways nobody should.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.checking.answers import AnswerItem
from robodyn.solvers.checking.check import check_item
from robodyn.solvers.checking.keys import load_keys
from robodyn.solvers.checking.results import Settings
from robodyn.solvers.time_limit import time_limit

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
DATA = Path(__file__).resolve().parents[1] / "data" / "answers"

# The seed's tau_1 with the m_1 the source drops (see u05-e10.yaml).
TAU_1 = "(m1+m2+m3)*d1_ddot - m3*(L3+l3)*(theta2_ddot*sin(theta2) + theta2_dot**2*cos(theta2))"


@pytest.fixture(scope="module")
def keys():
    return load_keys([EXERCISES / "u05-e09.yaml", EXERCISES / "u05-e10.yaml", DATA / "keys"])


def grade(keys, exercise, item, text, settings=Settings()):
    return check_item(keys.get(exercise), AnswerItem(exercise, item, text), settings)


# --------------------------------------------------------------------------- right, written differently

@pytest.mark.parametrize("item, text", [
    # tau_1 expanded, factored, in LaTeX, with the motion terms in another order
    ("tau.1", TAU_1),
    ("tau.1", "m1*d1_ddot + m2*d1_ddot + m3*d1_ddot - L3*m3*theta2_ddot*sin(theta2) - l3*m3*theta2_ddot*sin(theta2)"
              " - L3*m3*theta2_dot^2*cos(theta2) - l3*m3*theta2_dot^2*cos(theta2)"),
    ("tau.1", r"(m_1 + m_2 + m_3) \ddot{d}_1 - m_3 (L_3 + l_3) \ddot{\theta}_2 \sin\theta_2"
              r" - m_3 (L_3 + l_3) \dot{\theta}_2^2 \cos\theta_2"),
    # M_22 with cos^2 = 1 - sin^2 (the trig identity must not matter)
    ("M.2.2", "Ix3*sin(theta3)^2 + Iy3*cos(theta3)^2 + m3*(L3+l3)^2 + Iz2"),
    ("M.2.2", "Ix3*sin(theta3)^2 + Iy3*(1 - sin(theta3)^2) + m3*(L3^2 + 2*L3*l3 + l3^2) + Iz2"),
    ("M.2.2", "Iy3 + (Ix3 - Iy3) sin(theta3)^2 + m3 (L3 + l3)^2 + Iz2"),
    # tau_3 with the double angle: s3 c3 = sin(2 theta3)/2
    ("tau.3", "Iz3*theta3_ddot + (Iy3 - Ix3)*theta2_dot^2*sin(2*theta3)/2"),
    # G as a row vector and as a LaTeX column
    ("G", "[0, g*m3*(L3 + l3)*cos(theta2), 0]"),
    ("G", r"\begin{pmatrix} 0 \\ m_3 g (L_3 + l_3) \cos\theta_2 \\ 0 \end{pmatrix}"),
    ("G.2", r"g m_3 \left(L_3 + l_3\right) \cos{\left(\theta_2\right)}"),
])
def test_right_answers_written_differently_are_correct(keys, item, text):
    result = grade(keys, "u05-e10", item, text)
    assert result.verdict == "correct", result.diagnoses
    assert result.score == 1.0 and result.max_score == 1.0
    assert result.notes == ()


@pytest.mark.parametrize("item, text", [
    # the cone of exercise 9: I^1 = diag(3/20 m R^2 + 1/10 m h^2, same, 3/10 m R^2)
    ("inertia.1", "[[3*m*R**2/20 + m*h**2/10, 0, 0], [0, 3*m*R**2/20 + m*h**2/10, 0], [0, 0, 3*m*R**2/10]]"),
    ("inertia.1", "[[0.15 m R^2 + 0.1 m h^2, 0, 0], [0, 0.15 m R^2 + 0.1 m h^2, 0], [0, 0, 0.3 m R^2]]"),
    ("inertia.1", "[[m (3 R^2 + 2 h^2)/20, 0, 0], [0, m (3 R^2 + 2 h^2)/20, 0], [0, 0, 3 m R^2/10]]"),
    ("inertia.1.1.1", r"\frac{3}{20} m R^2 + \frac{1}{10} m h^2"),
    ("inertia.1.3.3", "0.3*R^2*m"),
    ("center_of_mass", "[0, 0, h/4]"),
    ("center_of_mass.3", "0.25 h"),
    ("mass", "pi R^2 h rho / 3"),
])
def test_cone_results_as_decimals_fractions_and_latex_are_correct(keys, item, text):
    assert grade(keys, "u05-e09", item, text).verdict == "correct"


def test_a_rounded_constant_within_tolerance_is_accepted_with_a_note(keys):
    # 1e-10 relative: inside the 1e-8 tolerance, but symbolically not the key
    result = grade(keys, "u05-e09", "inertia.1.1.1", "0.15 m R^2 + 0.1 m h^2 + 0.0000000001 m R^2")
    assert result.verdict == "correct"
    assert [note.kind for note in result.notes] == ["within_tolerance"]


def test_a_decimal_that_is_only_close_is_wrong(keys):
    # 0.3333 m R^2 is 0.01 % off 1/3: far beyond 1e-8
    assert grade(keys, "u05-e09", "inertia.1.3.3", "0.29999 m R^2").verdict == "incorrect"


# --------------------------------------------------------------------------- partial credit and points

def test_mass_matrix_missing_m1_is_partial_with_m11_earning_two_of_its_three_terms(keys):
    # the seed's M: every entry right except M_11 = m2 + m3; the five non-zero entries count
    seed_M = ("[[m2 + m3, -m3*(L3+l3)*sin(theta2), 0],"
              " [-m3*(L3+l3)*sin(theta2), Ix3*sin(theta3)^2 + Iy3*cos(theta3)^2 + m3*(L3+l3)^2 + Iz2, 0],"
              " [0, 0, Iz3]]")
    result = grade(keys, "u05-e10", "M", seed_M)
    assert result.verdict == "partial"
    assert result.score == pytest.approx((4 + 2 / 3) / 5, abs=1e-6)
    assert [d.entry for d in result.diagnoses] == [(1, 1)]


def test_points_of_the_exercise_file_scale_the_score(keys):
    # t-cuboid sets points: {inertia.1: 2}; the key is diagonal, so only its 3 diagonal entries
    # count: the centre-of-mass tensor has 1 of I_xx's 3 terms right and one extra (1/6), none
    # of I_yy's 2 (0), 1 of I_zz's 2 and one extra (1/4)
    centre = "[[m (b^2 + c^2)/12, 0, 0], [0, m (a^2 + c^2)/12, 0], [0, 0, m (a^2 + b^2)/12]]"
    result = grade(keys, "t-cuboid", "inertia.1", centre)
    assert result.max_score == 2.0
    assert result.verdict == "partial"
    assert result.score == pytest.approx(2 * (1 / 6 + 0 + 1 / 4) / 3, abs=1e-6)


def test_a_vector_with_the_wrong_shape_is_incorrect(keys):
    result = grade(keys, "u05-e10", "G", "[0, g*m3*(L3 + l3)*cos(theta2)]")
    assert result.verdict == "incorrect"
    assert result.diagnoses[0].kind == "shape"
    assert result.diagnoses[0].data == {"expected": "3×1", "got": "2×1"}


# --------------------------------------------------------------------------- C

def _christoffel_variants(keys):
    key = keys["u05-e10"]
    q1, q2, q3 = key.qd
    C = key.results["C"]
    # u, v are both orthogonal to q̇, so S = u v^T - v u^T is skew with S q̇ = 0
    u = sp.Matrix([q2, -q1, 0])
    v = sp.Matrix([q3, 0, -q1])
    skew = u * v.T - v * u.T
    not_skew = u * v.T
    return C + skew, C + not_skew


def _matrix_text(matrix) -> str:
    return "[" + ", ".join("[" + ", ".join(str(x) for x in matrix.row(i)) + "]" for i in range(matrix.rows)) + "]"


def test_a_coriolis_matrix_other_than_christoffels_with_skew_mdot_minus_2c_is_correct(keys):
    other, _ = _christoffel_variants(keys)
    result = grade(keys, "u05-e10", "C", _matrix_text(other))
    assert result.verdict == "correct"
    assert [note.kind for note in result.notes] == ["not_christoffel"]


def test_a_coriolis_matrix_with_right_c_qdot_but_no_skew_symmetry_is_not_correct(keys):
    _, other = _christoffel_variants(keys)
    result = grade(keys, "u05-e10", "C", _matrix_text(other))
    assert result.verdict in ("partial", "incorrect")
    assert [d.kind for d in result.diagnoses] == ["not_skew"]


def test_entries_of_c_compare_with_the_christoffel_symbols(keys):
    other, _ = _christoffel_variants(keys)
    # C_12 of the other split is not Christoffel's C_12, although C q̇ agrees: it has
    # Christoffel's two terms and one more, so it earns (2 - 1/2)/2 of the point
    entry = grade(keys, "u05-e10", "C.1.2", str(other[0, 1]))
    assert (entry.verdict, entry.score) == ("partial", 0.75)
    assert grade(keys, "u05-e10", "C.1.2", "-m3*(L3+l3)*theta2_dot*cos(theta2)").verdict == "correct"


# --------------------------------------------------------------------------- items that do not exist

def test_unknown_item_and_unknown_exercise_are_invalid_and_worth_nothing(keys):
    unknown_item = grade(keys, "u05-e10", "tau.4", "0")
    assert unknown_item.verdict == "invalid" and unknown_item.max_score == 0
    assert unknown_item.diagnoses[0].kind == "unknown_item"
    unknown_exercise = grade(keys, "u05-e99", "tau.1", "0")
    assert unknown_exercise.verdict == "invalid" and unknown_exercise.diagnoses[0].kind == "unknown_exercise"


# --------------------------------------------------------------------------- hostile answers

SENTINEL = Path("/tmp/robodyn-check-pwned")


@pytest.mark.parametrize("text", [
    f"__import__('os').system('touch {SENTINEL}')",
    f'__import__("os").system("touch {SENTINEL}")',
    "().__class__.__bases__[0].__subclasses__()",
    "m1.__class__.__mro__",
    "lambda: 1",
    "(lambda x: x)(m1)",
    "9**9**9**9",
    "9^9^9^9",
    "m1" + " + m1" * 25_000,           # 100 000 characters
    "(" * 5000 + "m1" + ")" * 5000,    # 5 000 nested parentheses
    "open('/etc/passwd').read()",
    "eval('1')",
    "",
])
def test_hostile_answers_are_invalid_and_never_executed(keys, text):
    if SENTINEL.exists():
        SENTINEL.unlink()
    result = grade(keys, "u05-e10", "tau.1", text)
    assert result.verdict == "invalid", (text[:40], result.diagnoses)
    assert result.score == 0
    assert not SENTINEL.exists()


def test_an_absurdly_large_but_readable_answer_is_just_wrong(keys):
    # exp(exp(exp(exp(100)))) overflows every float: no point agrees with the key
    result = grade(keys, "u05-e10", "tau.1", "exp(exp(exp(exp(100))))")
    assert result.verdict == "incorrect" and result.score == 0


def test_parse_errors_point_at_the_position(keys):
    result = grade(keys, "u05-e10", "tau.1", "m1*d1_ddot + m3g")
    diagnosis = result.diagnoses[0]
    assert result.verdict == "invalid" and diagnosis.kind == "parse_error"
    assert "m3g" in diagnosis.data["message"]
    assert diagnosis.data["position"] == 14        # 1-based, where m3g starts


def test_an_answer_over_its_time_limit_is_invalid_not_a_hang(keys):
    slow = "(" + " + ".join(f"m{i % 3 + 1}*sin(theta2)^{i % 7 + 1}" for i in range(300)) + ")^2"
    result = grade(keys, "u05-e10", "tau.1", slow, Settings(answer_seconds=0.01))
    assert result.verdict == "invalid"
    assert result.diagnoses[0].kind == "timeout"


def test_time_limit_interrupts_a_busy_block_and_nests():
    with time_limit(5) as outer:
        with time_limit(0.05) as inner:
            while True:
                pass
        assert inner.expired
    assert not outer.expired
    # an outer limit that expires inside an inner one belongs to the outer one
    with time_limit(0.05) as outer:
        with time_limit(10) as inner:
            while True:
                pass
    assert outer.expired and not inner.expired


@pytest.mark.parametrize("item", ["tau.1", "M.1.1", "tau.2"])
def test_an_answer_whose_numbers_overflow_is_never_correct(keys, item):
    # each exponent is under the limit of 100, their product 9801 is not
    result = grade(keys, "u05-e10", item, "((m1/2-m2/2)^99)^99")
    assert result.verdict == "invalid" and result.score == 0
    assert "combined exponent 9801" in str(result.diagnoses[0].data)


def test_a_students_answers_past_the_file_budget_are_invalid_with_the_reason(keys, monkeypatch):
    from robodyn.solvers.checking import check
    from robodyn.solvers.checking.answers import StudentAnswers
    from robodyn.solvers.checking.check import check_student
    ticks = iter(range(100))   # one second each time the budget's clock is read
    monkeypatch.setattr(check, "monotonic", lambda: next(ticks))
    items = tuple(AnswerItem("u05-e10", "M.1.1", "m1 + m2 + m3") for _ in range(4)) + (
        AnswerItem("nope", "x", "1"),)
    student = StudentAnswers("A1", "Ana", "a.yaml", items)
    result, errors = check_student(student, keys, Settings(file_seconds=2.5), started=0)
    # the clock reads 0, 1, 2 before the first three answers (under 2.5 s), then 3
    assert [i.verdict for i in result.items] == ["correct"] * 3 + ["invalid"] * 2
    assert [i.diagnoses[0].kind for i in result.items[3:]] == ["file_timeout"] * 2
    assert [i.max_score for i in result.items[3:]] == [1, 0]   # an unknown exercise is worth 0
    assert (result.score, result.max_score) == (3, 4) and errors == []
    assert check_student(student, keys, Settings())[0].score == 4   # 60 s are plenty
