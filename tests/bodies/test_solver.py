"""Body exercises written in the exercise contract, against closed forms and units."""

import textwrap

import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve
from robodyn.solvers.expressions.units import convert, parse_quantity, parse_unit, unit_of


def solved(tmp_path, text):
    path = tmp_path / "body.yaml"
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    solution = solve(load_exercise(path))
    return solution, {s.name: s for s in solution.exercise.symbols.values()}


def test_cylinder_about_a_diameter_of_its_end_face(tmp_path):
    # textbook: I = m (R^2/4 + h^2/3) about a diameter of an end face
    solution, s = solved(tmp_path, """\
        id: cyl
        kind: body
        statement: s
        body: {shape: cylinder, dimensions: {radius: R, height: h}, mass: m}
        frames:
          end: {origin: [0, 0, -h/2]}
        """)
    m, R, h = s["m"], s["R"], s["h"]
    tensor = solution.results["inertia"]["end"]
    assert sp.simplify(tensor[0, 0] - m * (R**2 / 4 + h**2 / 3)) == 0
    assert sp.simplify(tensor[2, 2] - m * R**2 / 2) == 0
    assert solution.results["center_of_mass_in"]["end"] == sp.ImmutableMatrix([0, 0, h / 2])


def test_rotated_and_shifted_frame_by_origin_equals_the_p_com_form(tmp_path):
    # frame turned 90 degrees about x, origin at a corner of the box: both frame forms agree
    text = """\
        id: box
        kind: body
        statement: s
        body: {shape: cuboid, dimensions: {x: a, y: b, z: c}, mass: m}
        frames:
          A: {R: [[1, 0, 0], [0, 0, -1], [0, 1, 0]], origin: [-a/2, -b/2, -c/2]}
          B: {R: [[1, 0, 0], [0, 0, -1], [0, 1, 0]], p_com: [a/2, -c/2, b/2]}
        """
    solution, s = solved(tmp_path, text)
    A, B = solution.results["inertia"]["A"], solution.results["inertia"]["B"]
    assert sp.simplify(A - B) == sp.zeros(3)
    m, a, b, c = s["m"], s["a"], s["b"], s["c"]
    # about the corner, axes (x, -z, y): I_xx = m (b^2 + c^2)/3, I_xy' = +m a c / 4 (y' = -z)
    assert sp.simplify(A[0, 0] - m * (b**2 + c**2) / 3) == 0
    assert sp.simplify(A[0, 1] - m * a * c / 4) == 0


def test_a_cone_written_as_a_cylindrical_region_equals_the_cone_primitive(tmp_path):
    cone, _ = solved(tmp_path, """\
        id: c1
        kind: body
        statement: s
        body: {shape: cone, dimensions: {radius: R, height: h}, mass: m}
        """)
    custom, _ = solved(tmp_path, """\
        id: c2
        kind: body
        statement: s
        body:
          shape: custom
          mass: m
          density: rho
          region:
            coordinates: cylindrical
            bounds: {r: [0, R*(1 - z/h)], phi: [0, 2*pi], z: [0, h]}
        """)
    for key in ("center_of_mass", "inertia_com"):
        assert sp.simplify(sp.Matrix(custom.results[key]) - sp.Matrix(cone.results[key])) == sp.zeros(*cone.results[key].shape)


def test_density_only_results_are_written_with_the_density(tmp_path):
    solution, s = solved(tmp_path, """\
        id: sph
        kind: body
        statement: s
        body: {shape: sphere, dimensions: {radius: R}, density: rho}
        """)
    R, rho = s["R"], s["rho"]
    assert sp.simplify(solution.results["mass"] - sp.Rational(4, 3) * sp.pi * R**3 * rho) == 0
    assert sp.simplify(solution.results["inertia_com"][0, 0] - sp.Rational(8, 15) * sp.pi * rho * R**5) == 0


def test_rod_with_numeric_values_in_grams_and_centimetres(tmp_path):
    solution, _ = solved(tmp_path, """\
        id: rod
        kind: body
        statement: s
        body: {shape: rod, dimensions: {length: L}, mass: m}
        frames:
          tip: {origin: [0, 0, L/2]}
        values: {L: 60 cm, m: 0.5 kg}
        units: {length: cm, mass: g}
        """)
    # m L^2 / 3 about the end = 500 g * 3600 cm^2 / 3
    assert float(solution.numeric["inertia"]["tip"][0, 0]) == pytest.approx(600000.0)
    assert float(solution.numeric["inertia"]["tip"][2, 2]) == 0.0
    assert float(solution.numeric["mass"]) == pytest.approx(500.0)


def test_want_limits_what_is_computed_and_shown(tmp_path):
    solution, _ = solved(tmp_path, """\
        id: w
        kind: body
        statement: s
        body: {shape: cuboid, dimensions: {x: a, y: b, z: c}, mass: m}
        want: [center_of_mass]
        """)
    assert set(solution.results) == {"center_of_mass"}
    assert not any(step.key.startswith("body.inertia") for step in solution.steps)


def test_variable_density_with_a_mass_is_written_with_the_mass(tmp_path):
    # rho = k (1 + z/h) on a cylinder of height h centred at 0: the scale k follows from m
    solution, s = solved(tmp_path, """\
        id: v
        kind: body
        statement: s
        body:
          shape: custom
          mass: m
          density: k*(2 + z/h)
          region: {coordinates: cylindrical, bounds: {r: [0, R], phi: [0, 2*pi], z: [0, h]}}
        """)
    m, h = s["m"], s["h"]
    # z_c = ∫ z (2 + z/h) dz / ∫ (2 + z/h) dz over [0, h] = (h^2 + h^2/3) / (2h + h/2) = 8h/15
    assert sp.simplify(solution.results["center_of_mass"][2] - sp.Rational(8, 15) * h) == 0
    assert s["k"] not in solution.results["inertia_com"].free_symbols
    assert m in solution.results["inertia_com"].free_symbols


def test_units_are_exact():
    assert parse_quantity("100 mm") == (100, "mm", sp.Rational(1, 10))
    assert parse_quantity("2.7 g/cm^3")[2] == 2700
    assert parse_unit("kg*m^2") == (1, (1, 2))
    assert convert(sp.Rational(7, 1000), "inertia", "g*mm^2") == 7 * 10**6
    assert unit_of("inertia", {"mass": "g", "length": "mm"}) == "g*mm^2"
    with pytest.raises(Exception):
        convert(1, "mass", "mm")
