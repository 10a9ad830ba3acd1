"""A parameter named like an abbreviation of the documents (c2, s_1, c12) is refused."""

import textwrap

import pytest

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise import load_exercise

ARM = """\
id: rr
kind: robot
statement: s
robot:
  convention: standard
  links:
    - {joint: revolute, q: theta1, a: L1, mass: m1, com: [-l1, 0, 0], inertia: [0, 0, I1]}
    - {joint: JOINT, q: theta2, a: PARAM, mass: m2, com: [-l2, 0, 0], inertia: [0, 0, I2]}
want: [dynamics]
"""


def load(tmp_path, joint, param):
    path = tmp_path / "e.yaml"
    path.write_text(textwrap.dedent(ARM).replace("JOINT", joint).replace("PARAM", param),
                    encoding="utf-8")
    return load_exercise(path)


@pytest.mark.parametrize("param, printed", [("c2", "c₂"), ("s_1", "s₁"), ("c12", "c₁₂"),
                                            ("2*s12 + L2", "s₁₂")])
def test_a_clash_is_located_and_says_what_it_would_mean(tmp_path, param, printed):
    with pytest.raises(ExerciseError) as caught:
        load(tmp_path, "revolute", param)
    error = caught.value
    assert error.file == str(tmp_path / "e.yaml") and error.line == 8
    assert error.key == "robot.links[2].a"
    assert f"would print as {printed}" in error.message and "rename" in error.hint


@pytest.mark.parametrize("param", ["c3", "C2", "cx2", "c_len2"])
def test_names_that_read_as_nothing_else_are_kept(tmp_path, param):
    load(tmp_path, "revolute", param)


def test_only_revolute_joints_have_cosines(tmp_path):
    # joint 2 prismatic (q is still theta2 by name, as the file says): s2 reads as nothing
    path = tmp_path / "e.yaml"
    text = textwrap.dedent(ARM).replace("JOINT", "prismatic").replace("PARAM", "s2")
    path.write_text(text.replace("theta2", "d2"), encoding="utf-8")
    load_exercise(path)
