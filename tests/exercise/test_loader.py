"""Exercise files: what loads, and every kind of bad input with its located message."""

import textwrap
from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.loader import load_exercise

UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"

CONE = """\
id: cone
kind: body
statement: "A cone"
body:
  shape: cone
  dimensions: {radius: R, height: h}
  mass: m
"""

ROBOT = """\
id: arm
kind: robot
statement: "An arm"
robot:
  convention: modified
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: 0, d: 0, mass: m1, com: [l1, 0, 0], inertia: [0, 0, I1]}
    - {joint: prismatic, q: d2, alpha: 90, a: L1, mass: m2, com: [0, 0, 0], inertia: [Ix2, Iy2, Iz2, 0, 0, 0]}
"""


def write(tmp_path, text, name="ex.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def error_of(path) -> ExerciseError:
    with pytest.raises(ExerciseError) as info:
        load_exercise(path)
    return info.value


def test_every_unit05_file_loads():
    files = sorted(UNIT.glob("u05-e*.yaml"))
    assert len(files) >= 9
    ids = [load_exercise(f).id for f in files]
    assert ids[:9] == [f"u05-e0{i}" for i in range(1, 10)]


def test_symbols_in_positive_roles_are_positive_and_joint_variables_real(tmp_path):
    exercise = load_exercise(write(tmp_path, ROBOT))
    symbols = exercise.symbols
    assert symbols["m1"].is_positive and symbols["L1"].is_positive and symbols["l1"].is_positive
    assert symbols["g"].is_positive and symbols["Iz2"].is_positive
    assert symbols["theta1"].is_real and symbols["theta1"].is_positive is None
    link = exercise.problem.robot.links[1]
    assert link.alpha == sp.pi / 2 and link.d == symbols["d2"] and link.theta == 0
    assert link.qd.name == "d2_dot" and link.qdd.name == "d2_ddot"


def test_six_inertia_values_are_tensor_entries(tmp_path):
    text = ROBOT.replace("[Ix2, Iy2, Iz2, 0, 0, 0]", "[Ix2, Iy2, Iz2, Pxy, Pxz, Pyz]")
    tensor = load_exercise(write(tmp_path, text)).problem.robot.links[1].inertia
    names = [[str(e) for e in tensor.row(i)] for i in range(3)]
    assert names == [["Ix2", "Pxy", "Pxz"], ["Pxy", "Iy2", "Pyz"], ["Pxz", "Pyz", "Iz2"]]


@pytest.mark.parametrize("text,line,key,words", [
    (CONE.replace("  mass: m\n", "  mass: m\n  colour: red\n"), 8, "body.colour", "unknown key"),
    (CONE.replace("shape: cone", "shape: pyramid"), 5, "body.shape", "not one of"),
    (CONE.replace("radius: R, ", ""), 6, "body.dimensions", "missing key 'radius'"),
    (CONE.replace("mass: m", "mass: 2*/m"), 7, "body.mass", "cannot read"),
    (CONE.replace("mass: m", "mass: [1, 2]"), 7, "body.mass", "expected a formula"),
    (CONE.replace("kind: body", "kind: planet"), 2, "kind", "not one of"),
    (CONE.replace("id: cone\n", ""), None, None, "missing key 'id'"),
    (CONE + "frames:\n  '1': {origin: [0, 0]}\n", 9, "frames.1.origin", "expected 3 entries"),
    (CONE + "frames:\n  '1': {R: [[1, 0, 0], [0, 1, 0], [0, 0, -1]], origin: [0, 0, 0]}\n", 9,
     "frames.1.R", "not a rotation"),
    (CONE + "values: {R: 100 parsecs}\n", 8, "values.R", "unknown unit"),
    (CONE + "values: {Q: 100 mm}\n", 8, "values.Q", "no symbol 'Q'"),
    (CONE + "want: [mass, colour]\n", 8, "want[2]", "not one of"),
    (ROBOT.replace("joint: prismatic", "joint: spherical"), 9, "robot.links[2].joint", "not one of"),
    (ROBOT.replace("inertia: [0, 0, I1]", "inertia: [0, I1]"), 8, "robot.links[1].inertia", "wrong shape"),
    (ROBOT.replace("alpha: 90", "alpha: beta"), 9, "robot.links[2].alpha", "must be a number"),
    (ROBOT.replace("a: 0, d: 0,", "a: 0, d: 0, theta: theta1,"), 8, "robot.links[1].theta", "joint variable"),
    (ROBOT.replace("q: d2", "q: theta1"), 9, "robot.links[2].q", "used by two joints"),
    (ROBOT.replace(", mass: m1", ""), 8, "robot.links[1]", "missing key 'mass'"),
    (ROBOT + "values: {zeta: 1}\n", 10, "values.zeta", "no parameter 'zeta'"),
    (ROBOT + "values: {m1: heavy}\n", 10, "values.m1", "must be a number"),
])
def test_bad_exercise_gives_one_located_message(tmp_path, text, line, key, words):
    path = write(tmp_path, text)
    error = error_of(path)
    assert error.file == str(path)
    assert error.line == (line if line is not None else 1)
    assert error.key == key
    assert words in error.message
    assert str(error).startswith(f"{path}:{error.line}: ")


def test_yaml_syntax_error_names_the_line(tmp_path):
    error = error_of(write(tmp_path, "id: x\nkind: body\nbody: {shape: cone\nstatement: s\n"))
    assert "YAML syntax error" in error.message and error.line == 4


def test_duplicate_key_is_an_error_not_silently_dropped(tmp_path):
    error = error_of(write(tmp_path, CONE + "id: again\n"))
    assert error.key == "id" and error.line == 8 and "duplicate" in error.message


def test_empty_file(tmp_path):
    error = error_of(write(tmp_path, ""))
    assert "empty" in error.message and error.line == 1


def test_a_list_instead_of_a_mapping(tmp_path):
    error = error_of(write(tmp_path, "- id: x\n- kind: body\n"))
    assert "must be a YAML mapping" in error.message


def test_non_utf8_bytes_name_the_line(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(CONE.replace('"A cone"', '"Un cono peque\xf1o"').encode("latin-1"))
    error = error_of(path)
    assert "not UTF-8" in error.message and error.line == 3


def test_missing_file():
    error = error_of(Path("/nonexistent/robodyn/ex.yaml"))
    assert "no such file" in error.message


def test_utf8_bom_is_accepted(tmp_path):
    path = tmp_path / "bom.yaml"
    path.write_bytes(b"\xef\xbb\xbf" + CONE.encode())
    assert load_exercise(path).id == "cone"


def test_python_tags_are_not_constructed(tmp_path):
    error = error_of(write(tmp_path, CONE.replace("mass: m", "mass: !!python/object/apply:os.system ['echo hi']")))
    assert "unsupported YAML tag" in error.message and error.line == 7


def test_custom_region_bound_may_only_use_outer_coordinates(tmp_path):
    text = """\
    id: c
    kind: body
    statement: s
    body:
      shape: custom
      density: rho
      region:
        coordinates: cylindrical
        bounds: {r: [0, R], phi: [0, 2*pi], z: [0, r]}
    """
    error = error_of(write(tmp_path, text))
    assert error.key == "body.region.bounds.z" and "integrated before" in error.message


def test_a_folder_never_drops_an_exercise_with_a_mistyped_kind(tmp_path):
    from robodyn.solvers.exercise.loader import exercise_files
    (tmp_path / "good.yaml").write_text((UNIT / "u05-e03.yaml").read_text(encoding="utf-8"), encoding="utf-8")
    typo = (UNIT / "u05-e03.yaml").read_text(encoding="utf-8").replace("kind:", "knd:", 1)
    (tmp_path / "typo.yaml").write_text(typo, encoding="utf-8")
    (tmp_path / "S01.yaml").write_text("student: {id: S01}\nanswers: {}\n", encoding="utf-8")
    found = [p.name for p in exercise_files([tmp_path])]
    assert found == ["good.yaml", "typo.yaml"]          # the answer file alone is skipped
    with pytest.raises(ExerciseError) as caught:
        load_exercise(tmp_path / "typo.yaml")
    assert "knd" in str(caught.value) or "kind" in str(caught.value)
