"""The course exercises (exercises/course) against their sources: textbook closed forms
typed here by hand, and Pinocchio for the arms. Nothing is compared with robodyn's own
formulas."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from oracles.pinocchio_dh import DHLink, DHRobot, gravity_vector, inverse_dynamics, mass_matrix
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve

COURSE = Path(__file__).resolve().parents[2] / "exercises" / "course"


def solved(name: str):
    exercise = load_exercise(COURSE / name)
    return exercise, solve(exercise)


def S(exercise, name: str) -> sp.Symbol:
    return exercise.symbols[name]


def same(a, b) -> bool:
    return sp.simplify(sp.Matrix(a) - sp.Matrix(b)) == sp.zeros(*sp.Matrix(a).shape)


def test_rod_about_its_centre_and_its_end():
    e, s = solved("c01-rod.yaml")
    m, L = S(e, "m"), S(e, "L")
    assert same(s.results["inertia_com"], sp.diag(m * L**2 / 12, m * L**2 / 12, 0))
    assert same(s.results["inertia"]["1"], sp.diag(m * L**2 / 3, m * L**2 / 3, 0))
    # 2 kg, 0.6 m: m L²/3 = 0.24 kg m²
    assert float(s.numeric["inertia"]["1"][0, 0]) == pytest.approx(0.24)


def test_sphere_about_a_tangent_axis_is_seven_fifths():
    e, s = solved("c02-sphere.yaml")
    m, R = S(e, "m"), S(e, "R")
    assert same(s.results["inertia_com"], sp.eye(3) * 2 * m * R**2 / 5)
    assert same(s.results["inertia"]["1"], sp.diag(2 * m * R**2 / 5, 7 * m * R**2 / 5, 7 * m * R**2 / 5))
    # steel ball, R = 50 mm: m = 4/3 π R³ ρ = 4.1102 kg = 4110.2 g
    assert float(s.numeric["mass"]) == pytest.approx(4 / 3 * np.pi * 0.05**3 * 7850 * 1000, rel=1e-12)


def test_thick_walled_tube():
    e, s = solved("c03-tube.yaml")
    m, a, b, h = (S(e, n) for n in ("m", "a", "b", "h"))
    Ixx = m * (3 * (a**2 + b**2) + h**2) / 12
    assert same(s.results["inertia_com"], sp.diag(Ixx, Ixx, m * (a**2 + b**2) / 2))
    assert same(s.results["inertia"]["1"], sp.diag(Ixx + m * h**2 / 4, Ixx + m * h**2 / 4, m * (a**2 + b**2) / 2))


def test_hemisphere_centre_of_mass_and_flat_face():
    e, s = solved("c04-hemisphere.yaml")
    m, R = S(e, "m"), S(e, "R")
    assert same(s.results["center_of_mass"], [0, 0, 3 * R / 8])
    assert same(s.results["inertia"]["1"], sp.eye(3) * 2 * m * R**2 / 5)
    assert same(s.results["inertia_com"], sp.diag(83 * m * R**2 / 320, 83 * m * R**2 / 320, 2 * m * R**2 / 5))


def test_steel_block_in_kilograms_and_millimetres():
    _, s = solved("c05-steel-block.yaml")
    m = 7850 * 0.2 * 0.1 * 0.05                      # 7.85 kg
    a, b, c = 200.0, 100.0, 50.0                       # mm
    assert float(s.numeric["mass"]) == pytest.approx(m)
    corner = np.array([[m * (b**2 + c**2) / 3, -m * a * b / 4, -m * a * c / 4],
                       [-m * a * b / 4, m * (a**2 + c**2) / 3, -m * b * c / 4],
                       [-m * a * c / 4, -m * b * c / 4, m * (a**2 + b**2) / 3]])
    np.testing.assert_allclose(np.array(s.numeric["inertia"]["1"], dtype=float), corner, rtol=1e-12)


def test_spong_elbow_matches_the_books_closed_forms():
    e, s = solved("c08-spong-elbow.yaml")
    m1, m2, l1, lc1, lc2, I1, I2, g = (S(e, n) for n in ("m1", "m2", "l1", "lc1", "lc2", "I1", "I2", "g"))
    t1, t2 = S(e, "theta1"), S(e, "theta2")
    c1, c2, c12 = sp.cos(t1), sp.cos(t2), sp.cos(t1 + t2)
    d11 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * c2) + I1 + I2
    d12 = m2 * (lc2**2 + l1 * lc2 * c2) + I2
    d22 = m2 * lc2**2 + I2
    assert same(s.results["M"], [[d11, d12], [d12, d22]])
    assert same(s.results["G"], [(m1 * lc1 + m2 * l1) * g * c1 + m2 * lc2 * g * c12, m2 * lc2 * g * c12])
    qd1, qd2 = (e.problem.robot.links[i].qd for i in (0, 1))
    h = -m2 * l1 * lc2 * sp.sin(t2)
    assert same(s.results["C"], [[h * qd2, h * (qd1 + qd2)], [-h * qd1, 0]])
    assert s.results["skew_symmetric"] is True


def test_cylindrical_rpp_arm_agrees_with_pinocchio():
    e, s = solved("c09-rpp-cylindrical.yaml")
    values = {"L1": 0.5, "l1": 0.2, "m1": 4.0, "Ix1": 0.03, "Iy1": 0.04, "Iz1": 0.05,
              "l2": 0.1, "m2": 2.5, "Ix2": 0.02, "Iy2": 0.025, "Iz2": 0.015,
              "l3": 0.3, "m3": 1.5, "Ix3": 0.01, "Iy3": 0.012, "Iz3": 0.002, "g": 9.81}
    oracle = DHRobot("standard", (
        DHLink("revolute", 0, 0, values["L1"], 0, values["m1"], (0, 0, -values["l1"]),
               np.diag([values["Ix1"], values["Iy1"], values["Iz1"]])),
        DHLink("prismatic", -np.pi / 2, 0, 0, 0, values["m2"], (0, values["l2"], 0),
               np.diag([values["Ix2"], values["Iy2"], values["Iz2"]])),
        DHLink("prismatic", 0, 0, 0, 0, values["m3"], (0, 0, -values["l3"]),
               np.diag([values["Ix3"], values["Iy3"], values["Iz3"]])),
    ), gravity=(0, 0, -values["g"]))
    links = e.problem.robot.links
    q, qd, qdd = ([getattr(link, kind) for link in links] for kind in ("q", "qd", "qdd"))
    subs = {S(e, name): value for name, value in values.items()}
    tau = sp.lambdify([*q, *qd, *qdd], s.results["tau"].subs(subs), "numpy")
    M = sp.lambdify(q, s.results["M"].subs(subs), "numpy")
    G = sp.lambdify(q, s.results["G"].subs(subs), "numpy")
    rng = np.random.default_rng(11)
    for _ in range(5):
        x = rng.uniform(-1.5, 1.5, size=(3, 3))
        np.testing.assert_allclose(np.ravel(tau(*x[0], *x[1], *x[2])),
                                   inverse_dynamics(oracle, *x), atol=1e-10)
        np.testing.assert_allclose(np.asarray(M(*x[0]), dtype=float), mass_matrix(oracle, x[0]), atol=1e-10)
        np.testing.assert_allclose(np.ravel(G(*x[0])), gravity_vector(oracle, x[0]), atol=1e-10)
    assert s.results["methods_agree"] is True


def test_craig_2r_with_point_masses_is_craigs_equation_6_60():
    e, s = solved("c07-craig-2r-point-masses.yaml")
    m1, m2, l1, l2, g = (S(e, n) for n in ("m1", "m2", "l1", "l2", "g"))
    t1, t2 = S(e, "theta1"), S(e, "theta2")
    d1, d2 = (e.problem.robot.links[i].qd for i in (0, 1))
    a1, a2 = (e.problem.robot.links[i].qdd for i in (0, 1))
    c1, c2, s2, c12 = sp.cos(t1), sp.cos(t2), sp.sin(t2), sp.cos(t1 + t2)
    tau1 = (m2 * l2**2 * (a1 + a2) + m2 * l1 * l2 * c2 * (2 * a1 + a2) + (m1 + m2) * l1**2 * a1
            - m2 * l1 * l2 * s2 * d2**2 - 2 * m2 * l1 * l2 * s2 * d1 * d2
            + m2 * l2 * g * c12 + (m1 + m2) * l1 * g * c1)
    tau2 = m2 * l1 * l2 * c2 * a1 + m2 * l1 * l2 * s2 * d1**2 + m2 * l2 * g * c12 + m2 * l2**2 * (a1 + a2)
    assert same(s.results["tau"], [tau1, tau2])


def test_rrr_arm_with_a_tool_force_agrees_with_pinocchio_at_its_state():
    from oracles.from_exercise import oracle_of, state_of
    from oracles.pinocchio_dh import gravity_vector, rnea_with_tool_wrench
    e, s = solved("c10-rrr-standard-tool.yaml")
    dh, tool, f, n = oracle_of(e)
    q, qd, qdd = state_of(e)
    assert list(f) == [0.0, 0.0, -15.0]                     # "15 N" read as SI
    np.testing.assert_allclose(np.array(s.numeric["tau"], dtype=float).ravel(),
                               rnea_with_tool_wrench(dh, q, qd, qdd, tool, f, n), atol=1e-9)
    G = np.array(s.numeric["G"], dtype=float).ravel()
    np.testing.assert_allclose(G, gravity_vector(dh, q), atol=1e-9)
    assert G[0] == 0                                        # gravity does not load the vertical axis
    assert float(s.numeric["tool_wrench_torque"][0]) != 0   # the tool force does


def test_disc_with_an_off_centre_hole_by_composite_bodies():
    e, s = solved("c06-disc-with-hole.yaml")
    R, r, h, d, rho = (S(e, n) for n in ("R", "r", "h", "d", "rho"))
    m_disc, m_hole = rho * sp.pi * R**2 * h, rho * sp.pi * r**2 * h
    assert sp.simplify(s.results["mass"] - (m_disc - m_hole)) == 0
    assert same(s.results["center_of_mass"], [-r**2 * d / (R**2 - r**2), 0, 0])
    Izz_O = m_disc * R**2 / 2 - (m_hole * r**2 / 2 + m_hole * d**2)
    assert sp.simplify(s.results["inertia"]["O"][2, 2] - Izz_O) == 0
    # 150 mm disc, 20 mm thick, a 40 mm hole 80 mm off centre: 10.3085 kg, x_C = -6.1244 mm
    assert float(s.numeric["mass"]) == pytest.approx(7850 * np.pi * 0.02 * (0.15**2 - 0.04**2), rel=1e-12)
    assert float(s.numeric["center_of_mass"][0]) == pytest.approx(-0.04**2 * 80 / (0.15**2 - 0.04**2), rel=1e-12)


@pytest.mark.parametrize("name", sorted(p.name for p in COURSE.glob("*.yaml")))
def test_every_course_exercise_renders_in_every_text_format(name):
    from robodyn.templates.rendering import render_solution
    _, s = solved(name)
    for fmt in ("text", "md", "tex", "html"):
        for lang in ("es", "en"):
            assert render_solution(s, fmt, lang).strip()


def test_the_course_has_ten_exercises_each_citing_its_source():
    files = sorted(COURSE.glob("*.yaml"))
    assert len(files) == 10
    for path in files:
        head = path.read_text(encoding="utf-8").split("\nid:")[0]
        assert head.startswith("# Course exercise") and ("Source" in head or "Spong" in head
                                                        or "Craig" in head), path.name
