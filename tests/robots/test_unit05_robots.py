"""The seed's exercises 10 (PRR, Newton-Euler) and 11 (RRRR, Euler-Lagrange).

The matrices below are transcribed from the source document. Where the source is wrong
the mathematics wins and the test says so: exercise 10's tau_1 and M_11 drop m_1 (the
slider's own mass is carried by d_1 too).
"""

from pathlib import Path

import pytest
import sympy as sp
import yaml

from robodyn.solvers.robots.simplify import matrices_equal, vanishes
from robodyn.solvers.robots.solver import solve_robot

from support.textbook_robots import pointer, scara_rrp_standard
from support.unit05_robots import (L1, L2, L3, L4, Le, P, R, c, d1, e10_robot, e11_robot, exercise, g, l2,
                                   l3, l4, m1, m2, m3, m4, s, t1, t2, t3, t4)

ROOT = Path(__file__).resolve().parents[2]
@pytest.fixture(scope="module")
def e10():
    return solve_robot(exercise(e10_robot(), "newton-euler"))


@pytest.fixture(scope="module")
def e11():
    return solve_robot(exercise(e11_robot(), "euler-lagrange"))


def M(rows):
    return sp.ImmutableMatrix(rows)


def test_e10_link_transforms_match_tabla_01(e10):
    T = e10.results["T"]
    assert T["1"] == M([[1, 0, 0, L1], [0, 1, 0, 0], [0, 0, 1, d1], [0, 0, 0, 1]])
    assert T["2"] == M([[c(t2), -s(t2), 0, 0], [0, 0, 1, L2], [-s(t2), -c(t2), 0, 0], [0, 0, 0, 1]])
    # alpha_2 = +90 and d_3 = L3 give the source's T_3^2 with -L3 in the y row.
    assert T["3"] == M([[c(t3), -s(t3), 0, 0], [0, 0, -1, -L3], [s(t3), c(t3), 0, 0], [0, 0, 0, 1]])
    assert T["e"] == M([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, Le], [0, 0, 0, 1]])


def test_e10_tool_pose_matches_the_source(e10):
    expected = M([[c(t2) * c(t3), -c(t2) * s(t3), s(t2), L1 + (L3 + Le) * s(t2)],
                  [s(t3), c(t3), 0, L2],
                  [-s(t2) * c(t3), s(t2) * s(t3), c(t2), d1 + (L3 + Le) * c(t2)],
                  [0, 0, 0, 1]])
    assert matrices_equal(e10.results["T0"]["e"], expected)


def test_e10_slider_equation_includes_its_own_mass(e10):
    # The source writes (m2 + m3) d1_ddot: it forgets that link 1 itself slides with d1.
    # Gravity is along x0 and the slider along z0, so no gravity term appears.
    d1dd, t2d, t2dd = R("d1_ddot"), R("theta2_dot"), R("theta2_ddot")
    expected = ((m1 + m2 + m3) * d1dd - m3 * (L3 + l3) * s(t2) * t2dd
                - m3 * (L3 + l3) * c(t2) * t2d ** 2)
    assert e10.results["tau"][0] == expected          # same form, not only same value


def test_e10_rotational_equations_match_the_source(e10):
    d1dd, t2d, t2dd, t3d, t3dd = (R(n) for n in "d1_ddot theta2_dot theta2_ddot theta3_dot theta3_ddot".split())
    Ix3, Iy3, Iz3, Iz2 = P("Ix3"), P("Iy3"), P("Iz3"), P("Iz2")
    tau2 = (-m3 * (L3 + l3) * d1dd * s(t2)
            + (Ix3 * s(t3) ** 2 + Iy3 * c(t3) ** 2 + m3 * (L3 + l3) ** 2 + Iz2) * t2dd
            + 2 * t2d * t3d * (Ix3 - Iy3) * s(t3) * c(t3) + m3 * g * (L3 + l3) * c(t2))
    tau3 = Iz3 * t3dd + (-Ix3 + Iy3) * t2d ** 2 * s(t3) * c(t3)
    tau = e10.results["tau"]
    assert tau[1] == tau2 and tau[2] == tau3


def test_e10_factorization_matches_the_source_except_m1(e10):
    t2d, t3d = R("theta2_dot"), R("theta3_dot")
    Ix3, Iy3, Iz3, Iz2 = P("Ix3"), P("Iy3"), P("Iz3"), P("Iz2")
    k = m3 * (L3 + l3)
    assert e10.results["M"] == M([[m1 + m2 + m3, -k * s(t2), 0],
                                   [-k * s(t2), Ix3 * s(t3) ** 2 + Iy3 * c(t3) ** 2 + m3 * (L3 + l3) ** 2 + Iz2, 0],
                                   [0, 0, Iz3]])
    sc = s(t3) * c(t3)
    assert matrices_equal(e10.results["C"], M([[0, -k * t2d * c(t2), 0],
                                                [0, (Ix3 - Iy3) * t3d * sc, (Ix3 - Iy3) * t2d * sc],
                                                [0, (-Ix3 + Iy3) * t2d * sc, 0]]))
    assert e10.results["G"] == M([0, g * k * c(t2), 0])
    assert matrices_equal(e10.results["Mdot_minus_2C"],
                          M([[0, k * t2d * c(t2), 0],
                             [-k * t2d * c(t2), 0, -2 * (Ix3 - Iy3) * t2d * sc],
                             [0, 2 * (Ix3 - Iy3) * t2d * sc, 0]]))
    assert e10.results["skew_symmetric"] is True
    assert e10.results["methods_agree"] is True


def test_e11_tool_pose_and_centre_of_mass_4_match_the_source(e11):
    c1, s1, c4, s4 = c(t1), s(t1), c(t4), s(t4)
    c23, s23 = c(t2 + t3), s(t2 + t3)
    T40 = M([[c1 * c23 * c4 - s1 * s4, -s1 * c4 - c1 * c23 * s4, -c1 * s23, L2 * c1 + L3 * c1 * c(t2) + L4 * c1 * c23],
             [s1 * c23 * c4 + c1 * s4, c1 * c4 - s1 * c23 * s4, -s1 * s23, L2 * s1 + L3 * s1 * c(t2) + L4 * s1 * c23],
             [s23 * c4, -s4 * s23, c23, L1 + L3 * s(t2) + L4 * s23], [0, 0, 0, 1]])
    assert matrices_equal(e11.results["T0"]["4"], T40)
    pc4 = M([L2 * c1 + L3 * c1 * c(t2) + L4 * c1 * c23 - l4 * s1 * s4 + l4 * c1 * c23 * c4,
             L2 * s1 + L3 * s1 * c(t2) + l4 * c1 * s4 + L4 * s1 * c23 + l4 * s1 * c23 * c4,
             L1 + L3 * s(t2) + L4 * s23 + l4 * s23 * c4])
    assert matrices_equal(e11.results["com0"]["4"], pc4)
    assert matrices_equal(e11.results["com0"]["1"], M([L2 * c1, L2 * s1, 0]))


def test_e11_jacobians_of_link_4_match_the_source(e11):
    c1, s1, c4, s4 = c(t1), s(t1), c(t4), s(t4)
    c23, s23 = c(t2 + t3), s(t2 + t3)
    Jv4 = M([[-L2 * s1 - L3 * s1 * c(t2) - L4 * s1 * c23 - l4 * c1 * s4 - l4 * s1 * c23 * c4,
              -L3 * c1 * s(t2) - L4 * c1 * s23 - l4 * c1 * s23 * c4,
              -L4 * c1 * s23 - l4 * c1 * s23 * c4, -l4 * s1 * c4 - l4 * c1 * c23 * s4],
             [L2 * c1 + L3 * c1 * c(t2) - l4 * s1 * s4 + L4 * c1 * c23 + l4 * c1 * c23 * c4,
              -L3 * s1 * s(t2) - L4 * s1 * s23 - l4 * s1 * s23 * c4,
              -L4 * s1 * s23 - l4 * s1 * s23 * c4, l4 * c1 * c4 - l4 * s1 * c23 * s4],
             [0, L3 * c(t2) + L4 * c23 + l4 * c23 * c4, L4 * c23 + l4 * c23 * c4, -l4 * s23 * s4]])
    assert matrices_equal(e11.results["Jv"]["4"], Jv4)
    assert e11.results["Jw"]["4"] == M([[0, s1, s1, -c1 * s23], [0, -c1, -c1, -s1 * s23], [1, 0, 0, c23]])
    assert e11.results["Jw_link"]["4"] == M([[s23 * c4, -s4, -s4, 0], [-s23 * s4, -c4, -c4, 0], [c23, 0, 0, 1]])
    assert e11.results["Jw_link"]["2"] == M([[s(t2), 0, 0, 0], [c(t2), 0, 0, 0], [0, 1, 0, 0]])


def test_e11_potential_energy_matches_the_source(e11):
    s23 = s(t2 + t3)
    U = (m2 * g * (L1 + l2 * s(t2)) + m3 * g * (L1 + L3 * s(t2) + l3 * s23)
         + m4 * g * (L1 + L3 * s(t2) + L4 * s23 + l4 * s23 * c(t4)))
    assert vanishes(e11.results["potential_energy"] - U)


def test_e11_is_consistent_and_skew_symmetric(e11):
    assert e11.results["methods_agree"] is True
    assert e11.results["skew_symmetric"] is True
    # tau = M qdd + C qd + G, entry by entry
    robot = e11_robot()
    qd, qdd = sp.Matrix(robot.qd), sp.Matrix(robot.qdd)
    r = e11.results
    assert matrices_equal(r["tau"], r["M"] * qdd + r["C"] * qd + r["G"])


def _load_or_skip(name):
    loader = pytest.importorskip("robodyn.solvers.exercise.loader")
    return loader.load_exercise(ROOT / "exercises" / "unidad05" / f"{name}.yaml")


def test_e10_yaml_gives_the_same_model_as_tabla_01():
    ex = _load_or_skip("u05-e10")
    robot = ex.problem.robot
    assert ex.problem.method == "newton-euler"
    ours = solve_robot(exercise(e10_robot(), "newton-euler"))
    theirs = solve_robot(ex)
    # Compared as text: the loader may give a symbol other assumptions (Le is only real).
    assert {k: str(v) for k, v in theirs.results["T"].items()} == \
        {k: str(v) for k, v in ours.results["T"].items()}
    assert str(theirs.results["tau"]) == str(ours.results["tau"])
    assert robot.gravity == M([-g, 0, 0])


def test_e11_yaml_gives_the_same_dynamics_as_tabla_5_06():
    ex = _load_or_skip("u05-e11")
    ours = solve_robot(exercise(e11_robot(), "euler-lagrange"))
    theirs = solve_robot(ex)
    assert ex.problem.method == "euler-lagrange"
    assert str(theirs.results["M"]) == str(ours.results["M"])
    assert str(theirs.results["G"]) == str(ours.results["G"])


# --- every step key the solver emits has its formula and its prose ----------------------

def _templates():
    base = ROOT / "templates"
    formulas = yaml.safe_load((base / "formulas" / "robots.yaml").read_text(encoding="utf-8"))
    prose = {lang: yaml.safe_load((base / "i18n" / lang / "robots.yaml").read_text(encoding="utf-8"))
             for lang in ("es", "en")}
    return formulas, prose


def _placeholders(text):
    import re
    return set(re.findall(r"<<(\w+)>>", text or ""))


def test_every_emitted_key_has_a_formula_and_sentences_in_both_languages():
    solutions = [
        solve_robot(exercise(e10_robot(), "both")),
        solve_robot(exercise(e11_robot(), "euler-lagrange")),
        solve_robot(exercise(scara_rrp_standard(), "both")),
        solve_robot(exercise(pointer("standard", [0, P("F"), 0]), "both")),
        solve_robot(exercise(pointer("modified", [0, P("F"), 0]), "both")),
    ]
    formulas, prose = _templates()
    seen = set()
    for solution in solutions:
        for step in solution.steps:
            seen.add(step.key)
            if step.is_section:
                title = step.key[len("section."):]
                for lang in ("es", "en"):
                    assert title in prose[lang]["sections"], (lang, step.key)
                continue
            assert step.key in formulas, step.key
            for lang in ("es", "en"):
                assert step.key in prose[lang]["steps"], (lang, step.key)
                sentence = prose[lang]["steps"][step.key]
                assert _placeholders(sentence) <= set(step.labels), (lang, step.key)
            formula = formulas[step.key]
            assert _placeholders(formula.get("lhs")) | _placeholders(formula.get("rhs")) <= set(step.labels), step.key
        for note in solution.notes:
            for lang in ("es", "en"):
                assert note.key in prose[lang]["notes"], (lang, note.key)
    # Both conventions, both joint kinds and both methods were exercised.
    assert {"ne.outward.vdot.prismatic", "ne.std.outward.vdot.prismatic", "ne.std.inward.tool_moment",
            "el.tau.wrench", "fact.skew.holds", "kin.link_transform.standard"} <= seen
