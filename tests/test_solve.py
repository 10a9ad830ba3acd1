"""solve() dispatches by problem type; a concept's solution is its model answer; every solver
runs inside a stage named after the exercise (what --timeout reports)."""

from pathlib import Path

import pytest

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve
from robodyn.solvers.steps import Note, Solution, Step, section
from robodyn.solvers import time_limit

UNIT = Path(__file__).resolve().parents[1] / "exercises" / "unidad05"


def test_a_concept_exercise_is_answered_by_its_model_answer():
    exercise = load_exercise(UNIT / "u05-e03.yaml")
    solution = solve(exercise)
    assert solution.results["answer"] is exercise.problem.answer
    assert [step.key for step in solution.steps] == ["concept.answer"]


def test_solving_names_its_stage(monkeypatch):
    seen = []
    real = time_limit.stage

    def spy(description):
        seen.append(description)
        return real(description)
    monkeypatch.setattr("robodyn.solvers.solve.stage", spy)
    solve(load_exercise(UNIT / "u05-e08.yaml"))
    assert seen == ["solving u05-e08"]


def test_steps_and_solutions_are_frozen_records():
    step = Step("body.mass", labels={"i": 1}, forms=(1, 2))
    assert step.result == 2 and not step.is_section
    assert section("body").is_section and section("body").key == "section.body"
    with pytest.raises(TypeError):
        step.labels["i"] = 2
    solution = Solution(exercise=None, results={"mass": 3}, steps=[step], notes=[Note("n", {"a": 1})])
    assert solution.steps == (step,) and solution.notes[0].data["a"] == 1
    with pytest.raises(TypeError):
        solution.results["mass"] = 4
