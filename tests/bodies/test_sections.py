"""The body solver's sections: which ones ``want`` asks for, and in which order they come."""

import textwrap

import pytest

from robodyn.solvers.bodies import solve_body
from robodyn.solvers.bodies.solver import Sections
from robodyn.solvers.exercise import load_exercise

BOX = """\
id: box
kind: body
statement: s
body: {shape: cuboid, dimensions: {x: a, y: b, z: c}, mass: m}
frames:
  corner: {origin: [-a/2, -b/2, -c/2]}
values: {a: 1, b: 2, c: 3, m: 6}
"""


@pytest.mark.parametrize("want,flags", [
    (("mass",), (False, False, False)),
    (("center_of_mass",), (True, False, False)),
    (("inertia_com",), (True, True, False)),
    (("inertia",), (True, True, True)),
    (("mass", "center_of_mass", "inertia_com", "inertia"), (True, True, True)),
])
def test_sections_follow_want(want, flags):
    sections = Sections.of(want)
    assert (sections.center_of_mass, sections.tensor, sections.frames) == flags


def solved(tmp_path, want):
    path = tmp_path / "box.yaml"
    path.write_text(textwrap.dedent(BOX) + (f"want: [{', '.join(want)}]\n" if want else ""),
                    encoding="utf-8")
    return solve_body(load_exercise(path))


def headings(solution):
    return [step.key.removeprefix("section.") for step in solution.steps if step.is_section]


def test_all_sections_in_the_order_of_the_solution(tmp_path):
    solution = solved(tmp_path, ())
    assert headings(solution) == ["body.mass", "body.center_of_mass", "body.inertia_com",
                                  "body.frames", "body.numeric"]
    assert set(solution.results) == {"mass", "center_of_mass", "inertia_com", "inertia",
                                     "center_of_mass_in"}
    assert set(solution.numeric) == {"mass", "center_of_mass", "inertia_com", "inertia"}
    assert float(solution.numeric["inertia"]["corner"][0, 0]) == pytest.approx(6 * (4 + 9) / 3)


def test_mass_only_has_the_mass_and_numeric_sections(tmp_path):
    solution = solved(tmp_path, ("mass",))
    assert headings(solution) == ["body.mass", "body.numeric"]
    assert set(solution.results) == {"mass"} and float(solution.numeric["mass"]) == 6


def test_the_tensor_at_the_centre_without_frames(tmp_path):
    solution = solved(tmp_path, ("inertia_com",))
    assert headings(solution) == ["body.mass", "body.center_of_mass", "body.inertia_com", "body.numeric"]
    assert [s.key for s in solution.steps].count("body.inertia.integral.moment") == 3
    assert "inertia" not in solution.results


def test_frames_without_values_have_no_numeric_section(tmp_path):
    path = tmp_path / "box.yaml"
    path.write_text(textwrap.dedent(BOX).replace("values: {a: 1, b: 2, c: 3, m: 6}\n", ""), encoding="utf-8")
    solution = solve_body(load_exercise(path))
    assert headings(solution)[-1] == "body.frames" and solution.numeric == {}
    keys = [s.key for s in solution.steps]
    assert keys[-3:] == ["body.frame.com", "body.frame.steiner", "body.frame.inverse"]
    assert solution.steps[-1].data["agrees"] is True
