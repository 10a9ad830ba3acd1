"""The solution cache: a hit is the same solution, any change to the file or the options is
another entry, a broken entry or cache folder is ignored (the exercise is solved), concurrent
writers never leave half an entry, and ``--no-cache`` neither reads nor writes.

Every test here uses a folder of its own (``tmp_path``); the rest of the suite shares the
run's cache (tests/conftest.py), never the user's."""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import sympy as sp
from typer.testing import CliRunner

from robodyn.solvers import solution_cache
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.pickling import dumps, loads
from robodyn.solvers.solution_cache import (
    CACHE_DIR_ENV, cache_folder, cached_solve, entry_key, fingerprint, store_solution, stored_solution,
)
from robodyn.solvers.solve import solve

ROOT = Path(__file__).resolve().parents[1]
UNIT = ROOT / "exercises" / "unidad05"
EXERCISE_FILES = sorted(path for path in (ROOT / "exercises").rglob("*.yaml") if "answers" not in path.name)


def exactly(solution) -> tuple:
    """Everything a solution holds. sympy's ``==`` is structural (``-(a + b)`` is not
    ``-a - b``, terms in another order differ), so equal tuples are the same solution."""
    steps = tuple((s.key, dict(s.labels), s.forms, dict(s.data)) for s in solution.steps)
    notes = tuple((n.key, dict(n.data)) for n in solution.notes)
    return dict(solution.results), dict(solution.numeric), steps, notes


def entries(folder: Path) -> list[Path]:
    return sorted((folder / "solutions").glob("*.pickle")) if (folder / "solutions").is_dir() else []


@pytest.fixture
def count_solves(monkeypatch):
    """Counts the exercises really solved (not served by the cache)."""
    calls = []
    real = solve

    def counting(exercise, *, form="auto"):
        calls.append(exercise.id)
        return real(exercise, form=form)
    monkeypatch.setattr("robodyn.solvers.solve.solve", counting)
    return calls


def copy(name: str, folder: Path, new_name: str | None = None) -> Path:
    target = folder / (new_name or name)
    target.write_bytes((UNIT / name).read_bytes())
    return target


# --------------------------------------------------------------------------- pickling

def _cases():
    for path in EXERCISE_FILES:
        kind = load_exercise(path).kind
        forms = ("readable", "cse") if kind == "robot" and path.parent.name == "unidad05" else ("auto",)
        for form in forms:
            yield pytest.param(path, form, id=f"{path.stem}-{form}")


@pytest.mark.parametrize("path, form", list(_cases()))
def test_every_exercise_s_solution_pickles_exactly(path, form):
    # bodies, concepts, robots readable and CSE (the arms beyond 4 joints are CSE by default)
    exercise = load_exercise(path)
    solution = solve(exercise, form=form)
    again = loads(dumps(solution))
    assert exactly(again) == exactly(solution)
    assert again.exercise == exercise


# --------------------------------------------------------------------------- hits and keys

def test_a_hit_returns_the_same_solution_without_solving(tmp_path, count_solves):
    path = copy("u05-e10.yaml", tmp_path)
    first = cached_solve(load_exercise(path), folder=tmp_path / "cache")
    assert count_solves == ["u05-e10"] and len(entries(tmp_path / "cache")) == 1
    second = cached_solve(load_exercise(path), folder=tmp_path / "cache")
    assert count_solves == ["u05-e10"]   # served by the cache
    assert exactly(second) == exactly(first)


def test_a_hit_runs_as_the_solving_stage(tmp_path, monkeypatch, count_solves):
    from robodyn.solvers import time_limit
    seen = []

    def spy(description):
        seen.append(description)
        return time_limit.stage(description)
    path = copy("u05-e08.yaml", tmp_path)
    cached_solve(load_exercise(path), folder=tmp_path / "cache")
    monkeypatch.setattr("robodyn.solvers.solution_cache.stage", spy)
    cached_solve(load_exercise(path), folder=tmp_path / "cache")
    assert seen == ["solving u05-e08"] and count_solves == ["u05-e08"]   # what --timeout names


def test_the_same_file_at_another_path_reports_the_new_path(tmp_path, count_solves):
    one = copy("u05-e08.yaml", tmp_path, "one.yaml")
    other = copy("u05-e08.yaml", tmp_path, "other.yaml")
    cached_solve(load_exercise(one), folder=tmp_path / "cache")
    exercise = load_exercise(other)
    solution = cached_solve(exercise, folder=tmp_path / "cache")
    assert count_solves == ["u05-e08"]
    assert solution.exercise is exercise and solution.exercise.source == other


def test_changing_one_byte_of_the_exercise_file_is_another_entry(tmp_path, count_solves):
    path = copy("u05-e09.yaml", tmp_path)
    before = cached_solve(load_exercise(path), folder=tmp_path / "cache")
    text = path.read_bytes()
    assert text.count(b"h: 100 mm") == 1
    path.write_bytes(text.replace(b"h: 100 mm", b"h: 900 mm"))   # one byte
    after = cached_solve(load_exercise(path), folder=tmp_path / "cache")
    assert count_solves == ["u05-e09", "u05-e09"]
    assert after.numeric["mass"] != before.numeric["mass"]
    assert len(entries(tmp_path / "cache")) == 2


def test_a_file_edited_between_loading_and_solving_is_never_served_stale(tmp_path, count_solves):
    path = copy("u05-e09.yaml", tmp_path)
    old = load_exercise(path)
    path.write_bytes(path.read_bytes().replace(b"h: 100 mm", b"h: 900 mm"))
    cached_solve(old, folder=tmp_path / "cache")   # stored under the new bytes, made from the old
    new = cached_solve(load_exercise(path), folder=tmp_path / "cache")
    assert count_solves == ["u05-e09", "u05-e09"]   # the entry's exercise is not this one
    assert new.numeric["mass"] == solve(load_exercise(path)).numeric["mass"]


def test_another_form_is_another_entry(tmp_path, count_solves):
    path = copy("u05-e10.yaml", tmp_path)
    readable = cached_solve(load_exercise(path), form="readable", folder=tmp_path / "cache")
    cse = cached_solve(load_exercise(path), form="cse", folder=tmp_path / "cache")
    assert count_solves == ["u05-e10", "u05-e10"] and len(entries(tmp_path / "cache")) == 2
    assert "cse" in cse.results and "cse" not in readable.results
    cached_solve(load_exercise(path), form="cse", folder=tmp_path / "cache")
    assert len(count_solves) == 2


def test_the_key_names_everything_a_solution_depends_on():
    key = json.loads(entry_key(b"id: x\n", form="cse"))
    assert set(key) == {"format", "content", "robodyn", "code", "sympy", "python", "options"}
    assert key["options"] == {"form": "cse"} and key["sympy"] == sp.__version__
    assert entry_key(b"id: x\n", form="cse") != entry_key(b"id: y\n", form="cse")
    assert entry_key(b"id: x\n", form="cse") != entry_key(b"id: x\n", form="readable")


def test_the_code_fingerprint_changes_with_any_byte_of_the_code(tmp_path):
    code = tmp_path / "solvers"
    (code / "robots").mkdir(parents=True)
    (code / "robots" / "dh.py").write_text("x = 1\n")
    (code / "data.yaml").write_text("a: 1\n")
    before = fingerprint({"solvers": code})
    (code / "__pycache__").mkdir()
    (code / "__pycache__" / "dh.cpython-311.pyc").write_bytes(b"\0")
    assert fingerprint({"solvers": code}) == before   # compiled files do not count
    (code / "robots" / "dh.py").write_text("x = 2\n")
    assert fingerprint({"solvers": code}) != before
    assert len(solution_cache.code_fingerprint()) == 64


# --------------------------------------------------------------------------- where

def test_the_folder_is_robodyn_cache_dir_then_xdg_then_home(tmp_path, monkeypatch):
    monkeypatch.setenv(CACHE_DIR_ENV, str(tmp_path / "mine"))
    assert cache_folder() == tmp_path / "mine"
    monkeypatch.delenv(CACHE_DIR_ENV)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache_folder() == tmp_path / "xdg" / "robodyn"
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/path")   # ignored, as XDG says
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert cache_folder() == tmp_path / "home" / ".cache" / "robodyn"


def test_robodyn_cache_dir_is_where_entries_go(tmp_path, monkeypatch, count_solves):
    monkeypatch.setenv(CACHE_DIR_ENV, str(tmp_path / "mine"))
    path = copy("u05-e01.yaml", tmp_path)
    cached_solve(load_exercise(path))
    cached_solve(load_exercise(path))
    assert len(entries(tmp_path / "mine")) == 1 and count_solves == ["u05-e01"]


def test_the_suite_never_uses_the_user_s_cache(session_cache_dir):
    assert os.environ[CACHE_DIR_ENV] == str(session_cache_dir)


# --------------------------------------------------------------------------- broken entries

def _corrupt(kind: str, entry: Path) -> None:
    data = entry.read_bytes()
    if kind == "truncated":
        entry.write_bytes(data[: len(data) // 2])
    elif kind == "one byte changed":
        entry.write_bytes(data[:-10] + bytes([data[-10] ^ 0xFF]) + data[-9:])
    elif kind == "empty":
        entry.write_bytes(b"")
    elif kind == "garbage":
        entry.write_bytes(os.urandom(4096))
    elif kind == "another key":
        header, _, rest = data.partition(b"\n")
        entry.write_bytes(header + b"\n" + b'{"format": 0}' + rest[rest.index(b"\n"):])
    elif kind == "a folder":
        entry.unlink()
        entry.mkdir()
    elif kind == "a link":
        target = entry.with_name("elsewhere")
        entry.rename(target)
        entry.symlink_to(target)


@pytest.mark.parametrize("kind", ["truncated", "one byte changed", "empty", "garbage", "another key",
                                  "a folder", "a link"])
def test_a_broken_entry_is_ignored_and_replaced(tmp_path, count_solves, kind, capfd):
    path = copy("u05-e08.yaml", tmp_path)
    first = cached_solve(load_exercise(path), folder=tmp_path / "cache")
    [entry] = entries(tmp_path / "cache")
    _corrupt(kind, entry)
    again = cached_solve(load_exercise(path), folder=tmp_path / "cache")
    assert count_solves == ["u05-e08", "u05-e08"] and exactly(again) == exactly(first)
    if kind != "a folder":   # a folder in the way is left alone: that exercise is never cached
        cached_solve(load_exercise(path), folder=tmp_path / "cache")
        assert count_solves == ["u05-e08", "u05-e08"]   # the replaced entry serves
    assert capfd.readouterr().err == ""


def test_an_unwritable_cache_folder_still_solves(tmp_path, count_solves, capfd):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    path = copy("u05-e08.yaml", tmp_path)
    for folder in (blocker, blocker / "below"):
        solution = cached_solve(load_exercise(path), folder=folder)
        assert "inertia" in solution.results
    assert count_solves == ["u05-e08", "u05-e08"] and capfd.readouterr().err == ""


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() == 0,
                    reason="root may write to any folder")
def test_a_read_only_cache_folder_still_solves(tmp_path, count_solves):
    folder = tmp_path / "cache"
    (folder / "solutions").mkdir(parents=True, mode=0o700)
    os.chmod(folder / "solutions", 0o500)
    try:
        path = copy("u05-e08.yaml", tmp_path)
        assert "inertia" in cached_solve(load_exercise(path), folder=folder).results
        assert entries(folder) == []
    finally:
        os.chmod(folder / "solutions", 0o700)


@pytest.mark.skipif(not hasattr(os, "geteuid"), reason="POSIX owners and modes")
def test_entries_in_a_folder_others_can_write_are_never_read(tmp_path, count_solves):
    path = copy("u05-e08.yaml", tmp_path)
    cached_solve(load_exercise(path), folder=tmp_path / "cache")
    os.chmod(tmp_path / "cache" / "solutions", 0o777)   # anyone could plant a pickle there
    try:
        assert stored_solution(load_exercise(path), folder=tmp_path / "cache") is None
        cached_solve(load_exercise(path), folder=tmp_path / "cache")
        assert count_solves == ["u05-e08", "u05-e08"]
    finally:
        os.chmod(tmp_path / "cache" / "solutions", 0o700)


def test_a_solution_too_big_is_not_stored(tmp_path, monkeypatch, count_solves):
    monkeypatch.setattr(solution_cache, "MAX_ENTRY_BYTES", 1000)
    path = copy("u05-e08.yaml", tmp_path)
    assert "inertia" in cached_solve(load_exercise(path), folder=tmp_path / "cache").results
    assert entries(tmp_path / "cache") == []


def test_the_cache_keeps_the_entries_used_most_recently_within_its_size(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    paths = [copy(f"u05-e0{n}.yaml", tmp_path) for n in range(1, 6)]
    names = []
    for path in paths:   # each exercise's entry, by storing it alone
        cached_solve(load_exercise(path), folder=tmp_path / path.stem)
        [entry] = entries(tmp_path / path.stem)
        names.append(entry.name)
    size = {name: (tmp_path / p.stem / "solutions" / name).stat().st_size for p, name in zip(paths, names)}
    for path in paths[:4]:
        cached_solve(load_exercise(path), folder=folder)
    for age, name in enumerate(names[:4]):   # known ages: exercise 1 the oldest
        os.utime(folder / "solutions" / name, ns=(10**18 + age * 10**9,) * 2)
    assert stored_solution(load_exercise(paths[0]), folder=folder) is not None   # used now
    monkeypatch.setattr(solution_cache, "MAX_TOTAL_BYTES", sum(size.values()) - size[names[1]])
    cached_solve(load_exercise(paths[4]), folder=folder)
    left = {entry.name for entry in entries(folder)}
    assert left == {names[0], names[2], names[3], names[4]}   # exercise 2 was used least recently
    assert sum(size[name] for name in left) <= solution_cache.MAX_TOTAL_BYTES


# --------------------------------------------------------------------------- concurrency

_WRITER = textwrap.dedent("""
    import sys
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.solution_cache import store_solution, stored_solution
    from robodyn.solvers.solve import solve
    path, folder = sys.argv[1], sys.argv[2]
    exercise = load_exercise(path)
    solution = solve(exercise)
    for _ in range(40):
        assert store_solution(exercise, solution, folder=folder)
        again = stored_solution(load_exercise(path), folder=folder)   # never half an entry
        assert again is not None and dict(again.results) == dict(solution.results)
    print("ok")
""")


def test_concurrent_writers_of_one_key_leave_a_valid_entry(tmp_path, count_solves):
    path = copy("u05-e08.yaml", tmp_path)
    folder = tmp_path / "cache"
    writers = [subprocess.Popen([sys.executable, "-c", _WRITER, str(path), str(folder)],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
               for _ in range(2)]
    for writer in writers:
        out, err = writer.communicate(timeout=120)
        assert writer.returncode == 0 and out.strip() == "ok", err[-2000:]
    assert len(entries(folder)) == 1
    assert sorted(p.name for p in (folder / "solutions").iterdir()) == [entries(folder)[0].name]
    assert stored_solution(load_exercise(path), folder=folder) is not None
    cached_solve(load_exercise(path), folder=folder)
    assert count_solves == []


# --------------------------------------------------------------------------- the commands

def _doctored(path: Path, folder: Path, form: str = "auto") -> None:
    """Plant in the cache a wrong solution for ``path``: a command that reads the cache shows it."""
    exercise = load_exercise(path)
    real = solve(exercise, form=form)
    inertia = {frame: 2 * tensor for frame, tensor in real.results["inertia"].items()}
    wrong = dataclasses.replace(real, results={**real.results, "inertia": inertia}, steps=())
    assert store_solution(exercise, wrong, form=form, folder=folder)


def _answers(folder: Path) -> Path:
    source = (UNIT / "source-answers.yaml").read_text(encoding="utf-8")
    e08 = source[source.index("  u05-e08:"):source.index("  u05-e09:")]
    path = folder / "answers.yaml"
    path.write_text("student: {id: T1, name: Test}\nanswers:\n" + e08, encoding="utf-8")
    return path


def _invoke(args: list[str], folder: Path, monkeypatch):
    from robodyn.cli.main import app
    monkeypatch.setenv(CACHE_DIR_ENV, str(folder))
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    return result.stdout


@pytest.mark.parametrize("command", ["solve", "render", "check"])
def test_no_cache_neither_reads_nor_writes(tmp_path, monkeypatch, command):
    path = copy("u05-e08.yaml", tmp_path)
    args = {"solve": ["solve", str(path), "--format", "json"],
            "render": ["render", str(path), "--format", "md"],
            "check": ["check", str(_answers(tmp_path)), "--key", str(path), "--format", "json"]}[command]
    empty = tmp_path / "empty"
    fresh = _invoke([*args, "--no-cache"], empty, monkeypatch)
    assert not empty.exists()   # nothing written
    planted = tmp_path / "planted"
    _doctored(path, planted)
    [entry] = entries(planted)
    before = entry.read_bytes(), entry.stat().st_mtime_ns
    assert _invoke([*args, "--no-cache"], planted, monkeypatch) == fresh   # nothing read
    assert (entry.read_bytes(), entry.stat().st_mtime_ns) == before
    assert _invoke(args, planted, monkeypatch) != fresh   # without it, the cache serves


def test_the_commands_fill_the_cache_and_agree_with_no_cache(tmp_path, monkeypatch):
    path = copy("u05-e10.yaml", tmp_path)
    folder = tmp_path / "cache"
    for args in (["solve", str(path), "--format", "json"], ["render", str(path), "--format", "md"],
                 ["solve", str(path), "--form", "cse"]):
        cold = _invoke(args, folder, monkeypatch)
        assert entries(folder)
        assert _invoke(args, folder, monkeypatch) == cold == _invoke([*args, "--no-cache"], folder, monkeypatch)
    assert len(entries(folder)) == 2   # form auto (solve, render) and cse


def test_the_options_are_in_the_help():
    from robodyn.cli.main import app
    for command in ("solve", "render", "check"):
        assert "--no-cache" in CliRunner().invoke(app, [command, "--help"]).stdout


def _robodyn(*args: str, folder: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, CACHE_DIR_ENV: str(folder), "ROBODYN_CACHE_DEBUG": "1", "COLUMNS": "160"}
    return subprocess.run([sys.executable, "-c", "from robodyn.cli.main import main; main()", *args],
                          capture_output=True, text=True, env=env, timeout=300)


def test_a_second_check_of_the_same_inputs_is_served_from_the_cache(tmp_path):
    key = tmp_path / "key"
    key.mkdir()
    for name in ("u05-e01.yaml", "u05-e08.yaml", "u05-e10.yaml"):
        copy(name, key)
    answers = _answers(tmp_path)
    folder = tmp_path / "cache"
    first = _robodyn("check", str(answers), "--key", str(key), folder=folder)
    assert first.returncode == 0, first.stderr
    assert first.stderr.count("robodyn cache: stored") == 3 and len(entries(folder)) == 3
    stored = {entry.name: entry.read_bytes() for entry in entries(folder)}
    second = _robodyn("check", str(answers), "--key", str(key), folder=folder)
    assert second.returncode == 0, second.stderr
    assert second.stderr.count("robodyn cache: hit") == 3
    assert "miss" not in second.stderr and "stored" not in second.stderr
    assert {entry.name: entry.read_bytes() for entry in entries(folder)} == stored
    assert second.stdout == first.stdout
