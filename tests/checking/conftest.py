"""Keys shared by the checking tests: robodyn's own solutions of the seed's exercises 9 (cone)
and 10 (PRR robot), and the cuboid with frames of tests/data/answers/keys."""

from __future__ import annotations

from pathlib import Path

import pytest

from robodyn.solvers.checking.keys import load_keys

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
DATA = Path(__file__).resolve().parents[1] / "data" / "answers"


@pytest.fixture(scope="session")
def unit_keys():
    return load_keys([EXERCISES / "u05-e09.yaml", EXERCISES / "u05-e10.yaml", DATA / "keys"])
