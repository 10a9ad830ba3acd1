"""`robodyn check`'s exit codes as a matrix: 0 every answer could be used, 1 some files,
lines or answers could not (each named file:line, the rest graded and written), 2 unusable
arguments or keys. Run as a real process, as a teacher's script would."""

from __future__ import annotations

from pathlib import Path

import pytest

from support.processes import run_robodyn

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = ROOT / "exercises" / "unidad05"
DATA = Path(__file__).resolve().parents[1] / "data" / "answers"
GOOD = DATA / "class" / "S01.yaml"


@pytest.fixture
def robodyn():
    return run_robodyn


@pytest.fixture(scope="module")
def key(unit_key_folder):
    return unit_key_folder


@pytest.mark.parametrize("answers, code, located", [
    ([GOOD], 0, None),
    ([GOOD, DATA / "class" / "S02.yaml"], 0, None),
    ([GOOD, DATA / "bad" / "latin1.yaml"], 1, "latin1.yaml:1:"),
    ([GOOD, DATA / "bad" / "duplicate.yaml"], 1, "duplicate.yaml:5:"),
    ([GOOD, DATA / "bad" / "syntax.yaml"], 1, "syntax.yaml:4:"),
    ([DATA / "bad" / "unknown.yaml"], 1, "unknown.yaml:4:"),
    ([GOOD, EXERCISES / "u05-e08.yaml"], 1, "u05-e08.yaml:1:"),   # a key where answers were meant
])
def test_answers_that_cannot_all_be_used_exit_1_and_are_named(robodyn, key, answers, code, located):
    result = robodyn("check", *answers, "--key", key)
    assert result.returncode == code, result.stderr
    assert "Traceback" not in result.stderr
    if located:
        assert f"/{located}" in result.stderr and result.stderr.startswith("error: ")
    else:
        assert "error" not in result.stderr
    assert "S01" in result.stdout or "B04" in result.stdout   # the rest is graded and shown


def test_a_key_file_given_without_key_is_no_longer_silently_fine(robodyn, key):
    # the old synopsis `--key PATH...` invited this: the second key became an answer file
    result = robodyn("check", GOOD, "--key", key, EXERCISES / "u05-e08.yaml")
    assert result.returncode == 1
    assert "u05-e08.yaml:1:" in result.stderr and "student" in result.stderr


def test_the_key_option_repeats(robodyn, key):
    result = robodyn("check", GOOD, "--key", key / "u05-e09.yaml", "--key", key / "u05-e10.yaml",
                     "--format", "json")
    assert result.returncode == 0, result.stderr
    assert '"errors": []' in result.stdout


@pytest.mark.parametrize("args, words", [
    ([GOOD], "no answer key"),
    ([GOOD, "--key", DATA / "bad" / "syntax.yaml"], "syntax.yaml"),
    ([GOOD, "--key", DATA / "nowhere.yaml"], "no such file"),
    ([DATA / "nowhere", "--key", EXERCISES / "u05-e10.yaml"], "no such file"),
    ([GOOD, "--key", EXERCISES / "u05-e10.yaml", "--jobs", "0"], "--jobs"),
])
def test_unusable_arguments_or_keys_exit_2(robodyn, args, words):
    result = robodyn("check", *args)
    assert result.returncode == 2
    assert words in result.stderr and "Traceback" not in result.stderr
