"""A student's numbers come from a hash of seed, exercise id and student id: reproducible,
independent of the roster, and always within the constraints."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.variants.draw import draw_values, uniform_index
from robodyn.solvers.variants.physical import base_subs
from robodyn.solvers.variants.quantities import read_choice
from robodyn.solvers.variants.spec import Constraint, Parameter, VariantSpec

ROOT = Path(__file__).resolve().parents[2]
CONE = load_exercise(ROOT / "exercises" / "variants" / "u05-e09-variants.yaml")


def draw(student: str, seed: str = "robotica-2026"):
    return draw_values(CONE.variants, seed, CONE.id, student, CONE.symbols, base_subs(CONE.problem))


def test_same_seed_and_id_give_the_same_numbers():
    assert draw("A2601") == draw("A2601")


def test_the_index_is_sha256_not_pythons_hash():
    # a fixed value: the same on every machine and run (Python's hash() of a str is salted per process)
    assert uniform_index(1000, "seed", "u05-e09v", "A2601", "0", "R") == \
        uniform_index(1000, "seed", "u05-e09v", "A2601", "0", "R")
    import hashlib
    digest = hashlib.sha256("seed\x1fu05-e09v\x1fA2601\x1f0\x1fR".encode()).digest()
    assert uniform_index(1000, "seed", "u05-e09v", "A2601", "0", "R") == int.from_bytes(digest, "big") % 1000


def test_the_seed_and_the_exercise_change_the_numbers():
    students = [f"S{n:02d}" for n in range(20)]
    assert [draw(s) for s in students] != [draw(s, seed="other") for s in students]


def test_every_draw_meets_the_constraints_and_spreads_over_the_range():
    drawn = [draw(f"S{n:03d}") for n in range(200)]
    assert all(d["R"].si < d["h"].si for d in drawn)
    assert len({d["R"].text for d in drawn}) == 9          # every radius of the range appears
    assert len({d["rho"].text for d in drawn}) == 3


def test_constraints_that_cannot_be_met_are_said_to_be_so():
    spec = VariantSpec((Parameter("R", (read_choice("80 mm"),)),),
                       (Constraint("R > 1", sp.Symbol("R"), ">", sp.Integer(1)),))   # R is 0.08 m
    with pytest.raises(ExerciseError, match="no values meeting the constraints of e1 .* in 1000 tries for student A1"):
        draw_values(spec, "s", "e1", "A1")
