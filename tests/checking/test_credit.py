"""Partial credit that measures the work (credit.py): considered entries, term credit, modes.

The keys are robodyn's own: the cone (u05-e09) and the PRR robot (u05-e10) of the seed, and
a horizontal planar 2R arm whose tau_1 has 8 terms (tests/data/credit/planar-arm.yaml).
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest
import sympy as sp
from typer.testing import CliRunner

from robodyn.solvers.checking import credit
from robodyn.solvers.checking.answers import AnswerItem
from robodyn.solvers.checking.check import check_item
from robodyn.solvers.checking.keys import load_keys
from robodyn.solvers.checking.results import Settings
from support.cli_apps import app_with

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = ROOT / "exercises" / "unidad05"
ARM = ROOT / "tests" / "data" / "credit" / "planar-arm.yaml"

# The planar arm's tau_1, its 8 terms written out one by one.
ARM_TERMS = ["l1^2 m1 theta1_ddot", "l1^2 m2 theta1_ddot", "2 l1 l2 m2 cos(theta2) theta1_ddot",
             "l2^2 m2 theta1_ddot", "l2^2 m2 theta2_ddot", "l1 l2 m2 cos(theta2) theta2_ddot",
             "- 2 l1 l2 m2 sin(theta2) theta1_dot theta2_dot", "- l1 l2 m2 sin(theta2) theta2_dot^2"]

# The seed's M: every entry right except M_11 = m2 + m3 (the source drops m1).
SEED_M = ("[[m2 + m3, -m3*(L3+l3)*sin(theta2), 0],"
          " [-m3*(L3+l3)*sin(theta2), Ix3*sin(theta3)^2 + Iy3*cos(theta3)^2 + m3*(L3+l3)^2 + Iz2, 0],"
          " [0, 0, Iz3]]")
SEED_TAU_1 = "(m2+m3)*d1_ddot - m3*(L3+l3)*(theta2_ddot*sin(theta2) + theta2_dot**2*cos(theta2))"


@pytest.fixture(scope="module")
def arm():
    return load_keys([ARM])["t-arm"]


def grade(key, item, text):
    return check_item(key, AnswerItem(key.id, item, text), Settings())


def _with_partial(tmp_path: Path, mode: str) -> Path:
    """A copy of u05-e10 whose exercise file says ``partial: <mode>``."""
    folder = tmp_path / mode
    folder.mkdir()
    text = (EXERCISES / "u05-e10.yaml").read_text(encoding="utf-8")
    (folder / "u05-e10.yaml").write_text(text.replace("method: newton-euler",
                                                      f"method: newton-euler\npartial: {mode}"),
                                         encoding="utf-8")
    return folder / "u05-e10.yaml"


# --------------------------------------------------------------------------- the canonical form

def _same_terms(a, b):
    return credit.terms_of(a) == credit.terms_of(b)


def test_angle_sums_and_multiples_are_the_terms_of_their_expansion():
    t2, t3, m, L = sp.symbols("theta2 theta3 m L", real=True)
    assert _same_terms(m * L * sp.sin(t2 + t3), m * L * (sp.sin(t2) * sp.cos(t3) + sp.cos(t2) * sp.sin(t3)))
    assert _same_terms(sp.sin(2 * t2) / 2, sp.sin(t2) * sp.cos(t2))
    assert len(credit.terms_of(m * L * sp.sin(t2 + t3))) == 2


def test_sin_squared_plus_cos_squared_is_one_and_cos_squared_one_minus_sin_squared():
    t, m, l, I = sp.symbols("theta m l I", real=True)
    assert _same_terms(m * l**2 * (sp.sin(t) ** 2 + sp.cos(t) ** 2), m * l**2)
    assert credit.terms_of(m * l**2 * (sp.sin(t) ** 2 + sp.cos(t) ** 2)) == {l**2 * m: 1}
    assert _same_terms(I * sp.cos(t) ** 2, I - I * sp.sin(t) ** 2)
    assert _same_terms(sp.cos(t) ** 3, sp.cos(t) - sp.sin(t) ** 2 * sp.cos(t))


def test_a_term_is_a_rational_coefficient_times_a_monomial():
    x, y = sp.symbols("x y", positive=True)
    assert credit.terms_of(3 * x * y / 4 - 2 * x + 5) == {x * y: sp.Rational(3, 4), x: -2, sp.Integer(1): 5}
    assert credit.terms_of(sp.Integer(0)) == {}


def test_powers_of_one_base_add_up_whichever_way_they_are_written():
    x, a, b = sp.symbols("x a b", positive=True)
    assert _same_terms(sp.sqrt(x) * (x + 1), x ** sp.Rational(3, 2) + sp.sqrt(x))
    assert _same_terms((x**2 + a) / x, x + a / x)
    assert _same_terms(a / (a + b) ** 2, a * ((a + b) ** -1) ** 2)
    assert credit.terms_of(sp.pi * a / 3) == {sp.pi * a: sp.Rational(1, 3)}


# --------------------------------------------------------------------------- term credit

def test_term_credit_counts_right_terms_and_takes_half_a_term_per_extra_one():
    x, y, z, w = sp.symbols("x y z w", positive=True)
    key = x + y + z + w
    assert credit.term_credit(x + y + z, key) == 0.75                  # one missing
    assert credit.term_credit(key + 7 * x * y, key) == (4 - 0.5) / 4   # one extra deducts
    assert credit.term_credit(x + y + z + 2 * w, key) == (3 - 0.5) / 4  # a wrong coefficient:
    #                                                                   one missing + one extra
    assert credit.term_credit(-key, key) == 0                           # never below 0
    assert credit.term_credit(key, key) == 0       # never 1: a right answer is not graded by terms
    assert credit.term_credit(x, sp.Integer(0)) == 0                    # nothing to earn


def test_past_the_term_cap_there_is_no_term_credit():
    names = sp.symbols("a0:10", positive=True)
    huge = sp.Add(*names) ** 4                       # 715 terms once expanded
    assert credit.terms_of(huge) is None
    assert credit.term_credit(huge + names[0], names[0] + names[1]) == 0
    started = time.monotonic()
    assert credit.terms_of((names[0] + names[1] + 1) ** 100) is None   # refused before expanding
    assert time.monotonic() - started < 1
    square = sp.Add(*names) ** 2                      # 55 terms
    assert len(credit.terms_of(square, cap=55)) == 55
    assert credit.terms_of(square, cap=54) is None


def test_past_the_time_budget_the_credit_is_zero_and_nothing_is_raised(monkeypatch):
    def slow(answer, expected):
        time.sleep(5)
        return 0.5

    monkeypatch.setattr(credit, "term_credit", slow)
    x, y = sp.symbols("x y", positive=True)
    started = time.monotonic()
    assert credit.scalar_fraction(x, x + y, "terms", 0.05) == 0
    assert credit.matrix_fraction([x, 0], [x + y, y], [False, False], "terms", 0.05) == 0
    assert time.monotonic() - started < 2


def test_no_credit_module_evaluates_text():
    source = (ROOT / "solvers" / "checking" / "credit.py").read_text(encoding="utf-8")
    for forbidden in ("sympify", "eval(", "parse_expr", "exec("):
        assert forbidden not in source


# --------------------------------------------------------------------------- considered entries

def test_zeros_left_zero_are_not_considered_and_filled_zeros_are_wrong():
    x, y = sp.symbols("x y", positive=True)
    expected = [sp.Integer(0), x, sp.Integer(0), y]
    assert credit.considered(expected, [True, False, False, True]) == [False, True, True, True]
    assert credit.entry_fraction(expected, [True, False, False, True]) == pytest.approx(1 / 3)
    assert credit.entry_fraction(expected, [True, True, True, True]) == 1
    with pytest.raises(ValueError):
        credit.matrix_fraction(expected, expected, [True] * 4, "most", 1)


def test_a_tensor_with_its_three_diagonal_entries_wrong_scores_0_not_two_thirds(unit_keys):
    # the cone's I^1 is diagonal; each diagonal entry has the wrong coefficients
    wrong = "[[m R^2/2, 0, 0], [0, m R^2/2, 0], [0, 0, m R^2/2]]"
    result = grade(unit_keys["u05-e09"], "inertia.1", wrong)
    assert (result.verdict, result.score) == ("incorrect", 0)


def test_g_with_its_sign_flipped_scores_0_not_two_thirds(unit_keys):
    result = grade(unit_keys["u05-e10"], "G", "[0, -g m3 (L3 + l3) cos(theta2), 0]")
    assert (result.verdict, result.score) == ("incorrect", 0)
    assert [d.kind for d in result.diagnoses] == ["sign"]


def test_a_zero_the_answer_fills_in_counts_as_a_wrong_entry(unit_keys):
    result = grade(unit_keys["u05-e10"], "G", "[1, g m3 (L3 + l3) cos(theta2), 0]")
    assert (result.verdict, result.score) == ("partial", 0.5)


def test_a_coriolis_matrix_without_skew_symmetry_counts_considered_entries(unit_keys):
    key = unit_keys["u05-e10"]
    q1, q2, q3 = key.qd
    u, v = sp.Matrix([q2, -q1, 0]), sp.Matrix([q3, 0, -q1])
    other = key.results["C"] + u * v.T       # C q̇ unchanged, Ṁ − 2C no longer skew
    text = "[" + ", ".join("[" + ", ".join(str(x) for x in other.row(i)) + "]" for i in range(3)) + "]"
    result = grade(key, "C", text)
    # C_12, C_22, C_32 right; C_23 wrong; C_11, C_13, C_21 were zeros, now filled: 3 of 7
    assert result.verdict == "partial" and result.score == pytest.approx(3 / 7, abs=1e-6)
    assert [d.kind for d in result.diagnoses] == ["not_skew"]


# --------------------------------------------------------------------------- through the checker

def test_a_tau_1_with_7_of_its_8_terms_scores_seven_eighths(arm):
    assert grade(arm, "tau.1", " + ".join(ARM_TERMS)).verdict == "correct"
    result = grade(arm, "tau.1", " + ".join(ARM_TERMS[:2] + ARM_TERMS[3:]))
    assert (result.verdict, result.score) == ("partial", 0.875)
    assert [d.kind for d in result.diagnoses] == ["missing_term"]


def test_an_extra_term_and_a_wrong_coefficient_deduct(arm):
    extra = grade(arm, "tau.1", " + ".join(ARM_TERMS) + " + m2 g l1 cos(theta1)")
    assert (extra.verdict, extra.score) == ("partial", (8 - 0.5) / 8)
    coefficient = grade(arm, "tau.1", " + ".join(["3 l1^2 m2 theta1_ddot" if t == "l1^2 m2 theta1_ddot" else t
                                                 for t in ARM_TERMS]))
    assert (coefficient.verdict, coefficient.score) == ("partial", (7 - 0.5) / 8)


def test_an_angle_sum_written_out_earns_the_same_terms(unit_keys):
    # tau_3 = Iz3 theta3_ddot + (Iy3 - Ix3) theta2_dot^2 s3 c3: the double angle, Iz3 missing
    result = grade(unit_keys["u05-e10"], "tau.3", "(Iy3 - Ix3)*theta2_dot^2*sin(2*theta3)/2")
    assert (result.verdict, result.score) == ("partial", pytest.approx(2 / 3, abs=1e-6))


def test_each_considered_entry_of_a_matrix_earns_its_term_credit(unit_keys, arm):
    # M_11 = m2 + m3 has 2 of its 3 terms; the other four non-zero entries are right
    result = grade(unit_keys["u05-e10"], "M", SEED_M)
    assert (result.verdict, result.score) == ("partial", pytest.approx((4 + 2 / 3) / 5, abs=1e-6))
    entry = grade(unit_keys["u05-e10"], "M.1.1", "m2 + m3")
    assert (entry.verdict, entry.score) == ("partial", pytest.approx(2 / 3, abs=1e-6))
    tau = grade(arm, "tau", "[" + " + ".join(ARM_TERMS[1:]) + ", 0]")
    assert (tau.verdict, tau.score) == ("partial", pytest.approx(7 / 8 / 2, abs=1e-6))


def test_partial_entries_scores_matrices_by_entries_and_expressions_all_or_nothing(tmp_path):
    key = load_keys([_with_partial(tmp_path, "entries")])["u05-e10"]
    assert key.partial == "entries"
    matrix = grade(key, "M", SEED_M)
    assert (matrix.verdict, matrix.score) == ("partial", pytest.approx(4 / 5, abs=1e-6))
    for item, text in (("tau.1", SEED_TAU_1), ("M.1.1", "m2 + m3")):
        result = grade(key, item, text)
        assert (result.verdict, result.score) == ("incorrect", 0)
        assert [d.kind for d in result.diagnoses] == ["missing_term"]   # the diagnosis stays


def test_partial_none_is_all_or_nothing(tmp_path):
    key = load_keys([_with_partial(tmp_path, "none")])["u05-e10"]
    for item, text in (("M", SEED_M), ("tau.1", SEED_TAU_1), ("G", "[1, g m3 (L3 + l3) cos(theta2), 0]")):
        result = grade(key, item, text)
        assert (result.verdict, result.score) == ("incorrect", 0), item
        assert result.diagnoses
    assert grade(key, "G", "[0, g m3 (L3 + l3) cos(theta2), 0]").verdict == "correct"


def test_the_partial_mode_reaches_the_json_report(tmp_path):
    from robodyn.cli.check_command import register
    answers = tmp_path / "ana.yaml"
    answers.write_text("student: {id: A1, name: Ana}\nanswers:\n  u05-e10:\n"
                       f"    tau.1: '{SEED_TAU_1}'\n    M: '{SEED_M}'\n", encoding="utf-8")
    app = app_with(register)
    scores = {}
    for mode in ("terms", "none"):
        key = _with_partial(tmp_path, mode)
        # τ₁ is consistent with the same answer's M₁₁: without follow-through it shows its own credit
        key.write_text(key.read_text(encoding="utf-8") + "follow_through: 0\n", encoding="utf-8")
        result = CliRunner().invoke(app, ["check", str(answers), "--key", str(key), "--format", "json",
                                          "--jobs", "1"])
        assert result.exit_code == 0, result.output
        items = json.loads(result.stdout)["students"][0]["items"]
        scores[mode] = {item["item"]: (item["verdict"], item["score"]) for item in items}
    assert scores["terms"] == {"tau.1": ("partial", 0.8571), "M": ("partial", 0.9333)}
    assert scores["none"] == {"tau.1": ("incorrect", 0), "M": ("incorrect", 0)}
