"""`check` and `render` read folders the same way: recursively, in path order, each
skipping the other's files (answer files in an exercise folder, exercise files in an
answer folder)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from robodyn.cli.render_command import collect_exercise_files
from robodyn.solvers.checking import answer_files, key_files
from support.processes import run_robodyn

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = ROOT / "exercises" / "unidad05"
DATA = Path(__file__).resolve().parents[1] / "data" / "answers"


@pytest.fixture
def robodyn_process():
    return run_robodyn


def _course(tmp_path: Path) -> Path:
    course = tmp_path / "course"
    (course / "week2" / "answers").mkdir(parents=True)
    shutil.copy(EXERCISES / "u05-e08.yaml", course / "u05-e08.yaml")
    shutil.copy(EXERCISES / "u05-e09.yaml", course / "week2" / "u05-e09.yaml")
    shutil.copy(DATA / "class" / "S01.yaml", course / "week2" / "answers" / "S01.yaml")
    return course


def test_render_and_check_keys_find_the_same_exercises_in_sub_folders(tmp_path):
    course = _course(tmp_path)
    names = [p.relative_to(course).as_posix() for p in collect_exercise_files([course])]
    assert names == ["u05-e08.yaml", "week2/u05-e09.yaml"]
    assert collect_exercise_files([course]) == key_files([course])


def test_answer_folders_are_searched_the_same_way(tmp_path):
    course = _course(tmp_path)
    assert [p.name for p in answer_files([course])] == ["S01.yaml"]


def test_render_of_a_folder_renders_its_sub_folders(robodyn_process, tmp_path):
    course = _course(tmp_path)
    result = robodyn_process("render", str(course), "--format", "md", "--lang", "en")
    assert result.returncode == 0, result.stderr
    assert "Exercise 8" in result.stdout and "Exercise 9" in result.stdout

