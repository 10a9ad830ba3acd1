"""Nonsense bodies are located errors (file:line: key, exit 2) through `robodyn validate`,
and the orientation keys read as the contract says."""

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.loader import load_exercise

HEAD = "id: bad\nkind: body\nstatement: s\n"

CASES = [
    ("body: {shape: sphere, dimensions: {radius: -0.1}, density: 7800}\n",
     4, "body.dimensions.radius", "must be positive"),
    ("body: {shape: tube, dimensions: {inner_radius: 0.2, outer_radius: 0.1, height: 1}, mass: m}\n",
     4, "body.dimensions.inner_radius", "wall"),
    ("body: {shape: cuboid, dimensions: {x: a, y: b, z: c}, mass: 0}\n",
     4, "body.mass", "must be positive"),
    ("body: {shape: cylinder, dimensions: {radius: R, height: -h}, mass: m}\n",
     4, "body.dimensions.height", "must be positive"),
    ("body:\n  shape: tube\n  dimensions: {inner_radius: a, outer_radius: b, height: h}\n  mass: m\n"
     "values: {a: 0.3, b: 0.2, h: 1}\n", 6, "body.dimensions.inner_radius", "with the values given"),
    ("body:\n  shape: custom\n  density: rho\n  region:\n    coordinates: cartesian\n"
     "    bounds: {x: [0, a], y: [b, 0], z: [0, 1]}\n", 9, "body.region.bounds.y", "empty"),
    ("body:\n  shape: composite\n  parts:\n"
     "    - {name: plate, shape: cuboid, dimensions: {x: a, y: b, z: t}, density: rho}\n"
     "    - {name: hole, shape: cylinder, dimensions: {radius: r, height: t}, density: rho, remove: true}\n"
     "values: {a: 0.1, b: 0.1, t: 0.01, r: 0.1, rho: 1000}\n", 6, "body.parts", "not positive"),
    ("body:\n  shape: composite\n  parts:\n    - {name: tip, shape: point, mass: 0}\n",
     7, "body.parts[1].mass", "must be positive"),
    ("body: {shape: point, mass: m, dimensions: {radius: r}}\n", 4, "body.dimensions", "point mass"),
    ("body: {shape: point, mass: m}\nframes:\n  \"1\": {origin: [0, 0, 0], R: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}\n",
     6, "frames.1.R", "reflection"),
    ("body: {shape: point, mass: m}\nframes:\n  \"1\": {origin: [0, 0, 0], R: [[1, 0.2, 0], [0, 1, 0], [0, 0, 1]]}\n",
     6, "frames.1.R", "not orthonormal"),
    ("body: {shape: point, mass: m}\nframes:\n  \"1\": {origin: [0, 0, 0], R: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], rpy: [0, 0, 0]}\n",
     6, "frames.1.rpy", "one orientation"),
]


@pytest.mark.parametrize("body,line,key,words", CASES, ids=[c[2] + "-" + c[3] for c in CASES])
def test_validate_reports_file_line_and_key_with_exit_2(tmp_path, body, line, key, words):
    path = tmp_path / "bad.yaml"
    path.write_text(HEAD + body, encoding="utf-8")
    robodyn = Path(sys.executable).with_name("robodyn")
    run = subprocess.run([str(robodyn), "validate", str(path)], capture_output=True, text=True)
    assert run.returncode == 2, run.stderr
    assert f"{path}:{line}: {key}: " in run.stderr and words in run.stderr, run.stderr


def loaded(tmp_path, text):
    path = tmp_path / "e.yaml"
    path.write_text(HEAD + textwrap.dedent(text), encoding="utf-8")
    return load_exercise(path)


def test_symbols_of_parts_are_positive(tmp_path):
    exercise = loaded(tmp_path, """\
        body:
          shape: composite
          parts:
            - {shape: cuboid, dimensions: {x: a, y: b, z: t}, density: rho, position: [d, 0, 0]}
            - {shape: rod, dimensions: {length: L}, mass: m_r}
        """)
    s = exercise.symbols
    assert all(s[n].is_positive for n in ("a", "b", "t", "rho", "L", "m_r"))
    assert s["d"].is_positive is None   # a position may be negative
    assert [p.name for p in exercise.problem.body.parts] == ["1", "2"]


def test_decimals_that_stand_for_exact_values_are_rounded_and_said_so(tmp_path):
    exercise = loaded(tmp_path, """\
        body: {shape: point, mass: m}
        frames:
          "1": {origin: [0, 0, 0], R: [[0.866, -0.5, 0], [0.5, 0.866, 0], [0, 0, 1]]}
          "2": {origin: [0, 0, 0], R: [[0.8660254, -0.5, 0], [0.5, 0.8660254, 0], [0, 0, 1]]}
          "3": {origin: [0, 0, 0], R: [[0.6, -0.8, 0], [0.8, 0.6, 0], [0, 0, 1]]}
          "4": {origin: [0, 0, 0], R: [[0.28, -0.96, 0], [0.96, 0.28, 0], [0, 0, 1]]}
          "5": {origin: [0, 0, 0], R: [[0.1234567, -0.99235, 0], [0.99235, 0.1234567, 0], [0, 0, 1]]}
          "6": {origin: [0, 0, 0], R: [[0.9659, -0.2588, 0], [0.2588, 0.9659, 0], [0, 0, 1]]}
        """)
    frames = {f.name: f for f in exercise.problem.frames}
    # 15°: the textbook's (√6 ± √2)/4, not nsimplify's sqrt(1/2 ± √3/4)
    assert frames["6"].R[0, 0] == (sp.sqrt(6) + sp.sqrt(2)) / 4
    assert frames["6"].R[1, 0] == (sp.sqrt(6) - sp.sqrt(2)) / 4 and frames["6"].reading == "rounded"
    assert frames["1"].R[0, 0] == sp.sqrt(3) / 2 and frames["1"].reading == "rounded"
    assert frames["2"].R == frames["1"].R
    assert frames["3"].reading == "exact" and frames["3"].R[0, 0] == sp.Rational(3, 5)
    assert frames["4"].reading == "exact"


def test_a_nearly_orthonormal_matrix_of_plain_decimals_is_kept_as_floats(tmp_path):
    c, s_ = 0.1234567, (1 - 0.1234567**2) ** 0.5
    exercise = loaded(tmp_path, f"""\
        body: {{shape: point, mass: m}}
        frames:
          "1": {{origin: [0, 0, 0], R: [[{c}, {-s_:.9f}, 0], [{s_:.9f}, {c}, 0], [0, 0, 1]]}}
        """)
    frame = exercise.problem.frames[0]
    assert frame.reading == "floats" and isinstance(frame.R[0, 0], sp.Float)
