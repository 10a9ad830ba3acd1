"""Fuzzing the exercise reader: whatever the bytes, the only failure is robodyn's ExerciseError.

Random bytes, random text over YAML's punctuation, and valid exercise files with mutations
(cut, repeated, swapped or spliced lines; inserted anchors, aliases, tags, escapes, control
characters) go through ``read_yaml`` / ``read_yaml_text`` and, for the mutated files, the
whole ``load_exercise``. Example counts are bounded and derandomised: a few seconds, and the
same examples on every run.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.exercise.yaml_source import read_yaml, read_yaml_text

ROOT = Path(__file__).resolve().parents[2]
SEEDS = sorted((ROOT / "exercises" / "unidad05").glob("u05-e*.yaml"))[:12] + \
    sorted((ROOT / "exercises" / "robots").glob("*.yaml"))[:1]
TEXTS = [path.read_text(encoding="utf-8") for path in SEEDS]

FUZZ = settings(max_examples=150, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

_YAML_BITS = ["&a ", "*a", "*b", "&b [*a, *a]", "<<: *a", "!!str ", "!!binary ", "!!set ", "!!float ",
              "? ", ": ", "- ", "[", "]", "{", "}", ",", "'", '"', "#", "|", ">", "\n", "  ", "\t",
              ".nan", ".inf", "-.inf", "1.0e+400", "1e400", "0x1F", "0o17", "2020-13-45", "~", "yes",
              "\\x01", "\\ud800", "\\0", "\x00", "\x07", "\x85", "\ufeff", "%YAML 1.1\n", "---\n",
              "...\n", "km", "mm", "kg/m^3", "10**99", "1/0", "sqrt(", "pi", "theta1", "m*R**2"]


@pytest.fixture(scope="module")
def folder():
    with tempfile.TemporaryDirectory() as name:
        yield Path(name)


def only_exercise_errors(call, *args) -> None:
    try:
        call(*args)
    except ExerciseError as error:
        assert error.file, error   # always names the file
        str(error).encode("utf-8")  # printable: no lone surrogates reach the terminal


@FUZZ
@given(st.binary(max_size=2000))
def test_random_bytes_read_from_a_file(folder, raw):
    path = folder / "fuzz.yaml"
    path.write_bytes(raw)
    only_exercise_errors(read_yaml, path)


@FUZZ
@given(st.text(max_size=500))
def test_random_text(text):
    only_exercise_errors(read_yaml_text, text, "fuzz.yaml")


@FUZZ
@given(st.lists(st.sampled_from(_YAML_BITS) | st.text(max_size=4), max_size=60).map("".join))
def test_random_yaml_punctuation(text):
    only_exercise_errors(read_yaml_text, text, "fuzz.yaml")


@st.composite
def mutated(draw) -> str:
    lines = draw(st.sampled_from(TEXTS)).splitlines(keepends=True)
    for _ in range(draw(st.integers(1, 4))):
        if not lines:
            break
        at = draw(st.integers(0, len(lines) - 1))
        action = draw(st.sampled_from(["cut", "repeat", "swap", "splice", "insert", "truncate"]))
        if action == "cut":
            del lines[at]
        elif action == "repeat":
            lines.insert(at, lines[at])
        elif action == "swap":
            other = draw(st.integers(0, len(lines) - 1))
            lines[at], lines[other] = lines[other], lines[at]
        elif action == "splice":
            column = draw(st.integers(0, len(lines[at])))
            lines[at] = lines[at][:column] + draw(st.sampled_from(_YAML_BITS)) + lines[at][column:]
        elif action == "insert":
            lines.insert(at, draw(st.text(max_size=30)) + "\n")
        else:
            lines[at] = lines[at][: draw(st.integers(0, len(lines[at])))]
    return "".join(lines)


@settings(FUZZ, max_examples=80)
@given(mutated())
def test_mutated_exercise_files_load_or_give_a_located_error(folder, text):
    path = folder / "mutated.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    only_exercise_errors(load_exercise, path)


def test_the_seeds_themselves_load():
    assert len(SEEDS) >= 10
    for path in SEEDS:
        assert load_exercise(path).id
