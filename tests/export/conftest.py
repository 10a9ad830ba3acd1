"""Fixtures of the export tests: an exercise file's fast model, a generated module imported."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.robots.cse import fast_model

EXERCISES = Path(__file__).resolve().parents[2] / "exercises"


@pytest.fixture()
def exercise_model():
    """``exercise_model("robots/puma560.yaml")``: the file's CSE model, values baked in."""
    def load(relative: str):
        exercise = load_exercise(EXERCISES / relative)
        return fast_model(exercise.problem.robot, exercise.problem.values)
    return load


@pytest.fixture()
def import_module():
    """``import_module(path)``: a generated Python file imported as a module."""
    def load(path: Path):
        spec = importlib.util.spec_from_file_location(path.stem, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module
    return load
