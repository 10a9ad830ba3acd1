"""Hostile answer files never stop a class: `robodyn check` as a user runs it (a bounded
subprocess), one hostile file among good ones. The hostile file or item is reported, every
other student is graded and right, and nothing is written outside the chosen outputs."""

from __future__ import annotations

import csv
import json
import os
import stat
from pathlib import Path

import pytest

from .conftest import assert_clean_error

HERE = Path(__file__).resolve().parent
KEY = HERE / "answers" / "key-box.yaml"
UNIT = HERE.parents[1] / "exercises" / "unidad05"


def _student(folder: Path, name: str, student: str, mass: str = "m", extra: str = "") -> Path:
    path = folder / name
    path.write_text(f"student: {{id: '{student}', name: 'N {student}'}}\nanswers:\n"
                    f"  h-box: {{mass: '{mass}', numeric.mass: '2 kg'{extra}}}\n", encoding="utf-8")
    return path


def _tree(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*")}


class Run:
    """A check of ``answers/`` (two good students, G1 and G2, plus what the test adds)."""

    def __init__(self, tmp_path: Path):
        self.root = tmp_path
        self.answers = tmp_path / "answers"
        self.answers.mkdir()
        _student(self.answers, "g1.yaml", "G1")
        _student(self.answers, "g2.yaml", "G2", mass="2*m")
        self.out = tmp_path / "out"
        self.gradebook = self.out / "grades.csv"
        self.feedback = self.out / "fb"

    def __call__(self, robodyn, *paths, extra=(), code=None):
        """``code`` 2 expects unusable arguments; otherwise the exit code is 1 exactly when
        the report has errors (something could not be used) and 0 when it has none."""
        before = _tree(self.root)
        result = robodyn("check", *(str(p) for p in (paths or [self.answers])), "--key", str(KEY),
                         "--gradebook", str(self.gradebook), "--feedback", str(self.feedback),
                         "--format", "json", "--jobs", "2", *extra)
        if code == 2:
            assert_clean_error(result, code=2)
            return result, None
        assert "Traceback" not in result.stderr, result.stderr[-2000:]
        reported = json.loads(result.stdout)["errors"]
        assert result.returncode == (1 if reported else 0), (result.returncode, reported)
        new = _tree(self.root) - before
        assert all(p == "out" or p.startswith("out/") for p in new), new   # only the outputs
        assert not [p for p in _tree(self.out) if ".tmp" in p or ".old" in p]
        self.data = json.loads(result.stdout)
        with open(self.gradebook, encoding="utf-8", newline="") as handle:
            self.rows = list(csv.reader(handle))
        return result, self.data

    def errors_of(self, name: str) -> list[dict]:
        return [e for e in self.data["errors"] if Path(e["file"]).name == name]

    def assert_good_students_graded(self) -> None:
        assert ["G1", "N G1", "h-box", "mass", "correct", "1", "1"] in self.rows
        assert ["G1", "N G1", "h-box", "numeric.mass", "correct", "1", "1"] in self.rows
        assert ["G2", "N G2", "h-box", "mass", "incorrect", "0", "1"] in self.rows
        assert {"G1.md", "G2.md"} <= {p.name for p in self.feedback.iterdir()}


@pytest.fixture
def run(tmp_path):
    return Run(tmp_path)


# --------------------------------------------------------------------------- numbers

@pytest.mark.parametrize("written", ["'1e400'", "'exp(1000)'", "'1e309'", ".nan", ".inf", "-.inf"])
def test_numbers_that_are_not_finite_make_that_item_invalid(robodyn, run, written):
    (run.answers / "h1.yaml").write_text(
        f"student: {{id: H1, name: Hostile}}\nanswers:\n  h-box: {{mass: m, numeric.mass: {written}}}\n",
        encoding="utf-8")
    run(robodyn)
    run.assert_good_students_graded()
    assert ["H1", "Hostile", "h-box", "numeric.mass", "invalid", "0", "1"] in run.rows
    assert ["H1", "Hostile", "h-box", "mass", "correct", "1", "1"] in run.rows
    (hostile,) = [s for s in run.data["students"] if s["id"] == "H1"]
    assert "finit" in hostile["items"][1]["feedback"]     # "no es un número finito" (a reason)


@pytest.mark.parametrize("written", ["((m/2 - a/2)^99)^99", "((m^99)^99)^99"])
def test_an_answer_whose_numbers_overflow_is_invalid_never_correct(robodyn, run, written):
    # each exponent is under the limit; sympy folds them into one of 9801 or more
    (run.answers / "h1.yaml").write_text(
        f"student: {{id: H1, name: Hostile}}\nanswers:\n  h-box: {{mass: '{written}', "
        f"inertia_com.1.1: '{written}'}}\n", encoding="utf-8")
    run(robodyn)
    run.assert_good_students_graded()
    assert ["H1", "Hostile", "h-box", "mass", "invalid", "0", "1"] in run.rows
    assert ["H1", "Hostile", "h-box", "inertia_com.1.1", "invalid", "0", "1"] in run.rows
    (hostile,) = [s for s in run.data["students"] if s["id"] == "H1"]
    assert all("9801" in item["feedback"] for item in hostile["items"])   # the reason


# --------------------------------------------------------------------------- files that cannot be read

LAUGHS = "".join(f"{x}: &{x} [" + ",".join([f"*{p}"] * 9) + "]\n"
                 for p, x in zip("abcdefgh", "bcdefghi"))

HOSTILE_YAML = {
    "control.yaml": ("student: {id: C1, name: \"Ctl\"}\nanswers:\n  h-box: {mass: \"m\x07\"}\n", (3, "U+0007")),
    "escaped.yaml": ("student: {id: \"E\\e[2J\", name: x}\nanswers:\n  h-box: {mass: m}\n", (1, "U+001B")),
    "recursive.yaml": ("student: {id: R1}\nanswers: &x {h-box: *x}\n", None),
    "deep.yaml": ("student: {id: D1}\nanswers: {h-box: {mass: " + "[" * 20000 + "]" * 20000 + "}}\n", None),
    "laughs.yaml": ("student: {id: L1}\na: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n" + LAUGHS
                    + "answers: {h-box: {mass: *i}}\n", None),
}


@pytest.mark.parametrize("name", sorted(HOSTILE_YAML))
def test_a_file_that_cannot_be_read_is_that_files_error(robodyn, run, name):
    text, line = HOSTILE_YAML[name]    # line: (line, what the message names) when it has one
    (run.answers / name).write_text(text, encoding="utf-8")
    run(robodyn)
    run.assert_good_students_graded()
    (error,) = run.errors_of(name)
    assert error["message"]
    if line is not None:
        assert (error["line"], line[1] in error["message"]) == (line[0], True)
    assert [s["id"] for s in run.data["students"]] == ["G1", "G2"]


def test_a_fifo_or_a_device_named_as_answers_is_an_error_not_a_hang(robodyn, run):
    fifo = run.root / "pipe.yaml"
    os.mkfifo(fifo)
    run(robodyn, run.answers, fifo, "/dev/null")
    run.assert_good_students_graded()
    messages = {Path(e["file"]).name: e["message"] for e in run.data["errors"]}
    assert "not a regular file" in messages["pipe.yaml"] and "not a regular file" in messages["null"]


def test_a_file_over_the_size_limit_is_refused(robodyn, run):
    big = run.answers / "big.yaml"
    big.write_text("student: {id: B1}\nanswers: {h-box: {mass: m}}\n#" + "x" * (5 * 2 ** 20) + "\n",
                   encoding="utf-8")
    run(robodyn)
    run.assert_good_students_graded()
    (error,) = run.errors_of("big.yaml")
    assert "larger than 5 MiB" in error["message"]


# --------------------------------------------------------------------------- a class CSV

def _class_csv(path: Path, rows: list[list[str]]) -> Path:
    with open(path, "w", encoding="utf-8", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["student_id", "student_name", "exercise", "item", "answer"])
        writer.writerows(rows)
    return path


def test_gradebook_cells_cannot_run_as_formulas(robodyn, run):
    _class_csv(run.answers / "class.csv", [
        ["=HYPERLINK(\"http://x\")", "@SUM(A1)", "h-box", "mass", "m"],
        ["-0.5", "+cmd|' /C calc'!A0", "h-box", "mass", "m"],
        ["T1", "\tTab", "h-box", "mass", "m"]])
    run(robodyn)
    run.assert_good_students_graded()
    assert ["'=HYPERLINK(\"http://x\")", "'@SUM(A1)", "h-box", "mass", "correct", "1", "1"] in run.rows
    assert ["-0.5", "'+cmd|' /C calc'!A0", "h-box", "mass", "correct", "1", "1"] in run.rows
    assert ["T1", "Tab", "h-box", "mass", "correct", "1", "1"] in run.rows    # names are stripped


def test_one_huge_csv_cell_invalidates_its_row_only(robodyn, run):
    _class_csv(run.answers / "class.csv", [
        ["C1", "Big", "h-box", "mass", "m" + " + m" * 40000],
        ["C1", "Big", "h-box", "numeric.mass", "2"],
        ["C2", "Fine", "h-box", "mass", "m"]])
    run(robodyn)
    run.assert_good_students_graded()
    assert ["C1", "Big", "h-box", "mass", "invalid", "0", "1"] in run.rows
    assert ["C1", "Big", "h-box", "numeric.mass", "correct", "1", "1"] in run.rows
    assert ["C2", "Fine", "h-box", "mass", "correct", "1", "1"] in run.rows


def test_a_control_character_in_a_csv_row_rejects_that_row(robodyn, run):
    _class_csv(run.answers / "class.csv", [["C1", "Bell\x07", "h-box", "mass", "m"],
                                           ["C2", "Fine", "h-box", "mass", "m"]])
    run(robodyn)
    run.assert_good_students_graded()
    (error,) = run.errors_of("class.csv")
    assert error["line"] == 2 and "U+0007" in error["message"]
    assert ["C2", "Fine", "h-box", "mass", "correct", "1", "1"] in run.rows
    assert not [row for row in run.rows if row[0] == "C1"]


# --------------------------------------------------------------------------- feedback documents

def test_student_text_cannot_inject_into_the_feedback(robodyn, run):
    path = run.answers / "evil.yaml"
    path.write_text("student: {id: E1, name: \"# Boss <script>alert(1)</script> $\\\\input{/etc/passwd}$\"}\n"
                    "answers:\n  h-box: {mass: \"m\"}\n", encoding="utf-8")
    run(robodyn)
    run.assert_good_students_graded()
    document = (run.feedback / "E1.md").read_text(encoding="utf-8")
    first = document.splitlines()[0]
    assert first.startswith("# ") and "\\# Boss" in first
    assert "<script>" not in document and "\\<script\\>" in document
    assert "$\\input" not in document and "\\$\\\\input\\{/etc/passwd\\}\\$" in document


def test_student_text_cannot_become_a_link_in_the_feedback(robodyn, run):
    (run.answers / "link.yaml").write_text(
        "student: {id: 'www.evil.example.com', name: 'https://evil.example.com/login'}\n"
        "answers:\n  h-box: {mass: m}\n", encoding="utf-8")
    run(robodyn)
    run.assert_good_students_graded()
    (document,) = [p.read_text(encoding="utf-8") for p in run.feedback.iterdir()
                   if p.name not in ("G1.md", "G2.md")]
    assert "https://" not in document and "www.evil" not in document
    assert document.splitlines()[0].endswith("https\\://evil.example.com/login (www\\.evil.example.com)")


def test_long_and_path_like_ids_give_bounded_files_inside_the_folder(robodyn, run):
    for n, student in enumerate(["x" * 300, "x" * 300 + "y", "../up", "a/b", "ñ" * 200]):
        _student(run.answers, f"id{n}.yaml", student)
    run(robodyn)
    run.assert_good_students_graded()
    names = sorted(p.name for p in run.feedback.iterdir())
    assert len(names) == 7 and all(len(n.encode()) <= 114 for n in names)
    assert "_up.md" in names and "a_b.md" in names
    assert sum(n.startswith("x" * 100 + "-") for n in names) == 2
    assert not (run.root / "up.md").exists() and not (run.out / "up.md").exists()
    assert len(run.data["students"]) == 7


def test_the_same_id_in_two_files_is_graded_once_and_reported(robodyn, run):
    _student(run.answers, "z-again.yaml", "G1", mass="3*m")
    run(robodyn)
    run.assert_good_students_graded()
    assert [row[0] for row in run.rows[1:]].count("G1") == 2          # mass and numeric.mass, once
    (error,) = run.errors_of("z-again.yaml")
    assert "g1.yaml" in error["message"] and "only the first" in error["message"]


# --------------------------------------------------------------------------- output paths

@pytest.mark.skipif(os.geteuid() != 0, reason="only root can replace /dev/null")
def test_a_device_as_gradebook_is_refused_and_left_alone(robodyn, run):
    result = robodyn("check", str(run.answers), "--key", str(KEY), "--gradebook", "/dev/null")
    assert_clean_error(result, code=2, says="regular file")
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_outputs_never_nest_or_hit_the_inputs(robodyn, run):
    fb = run.root / "fb"
    result = robodyn("check", str(run.answers), "--key", str(KEY), "--gradebook", str(fb / "X.md"),
                     "--feedback", str(fb))
    assert_clean_error(result, code=2, says="inside the feedback folder")
    result = robodyn("check", str(run.answers), "--key", str(KEY), "--feedback", str(run.answers))
    assert_clean_error(result, code=2, says="cannot hold an input")
    assert sorted(p.name for p in run.answers.iterdir()) == ["g1.yaml", "g2.yaml"]
    assert not fb.exists() and sorted(p.name for p in run.root.iterdir()) == ["answers"]


def test_the_feedback_folder_is_replaced_whole(robodyn, run):
    run.feedback.mkdir(parents=True)
    (run.feedback / "gone.md").write_text("old", encoding="utf-8")
    run(robodyn)
    assert sorted(p.name for p in run.feedback.iterdir()) == ["G1.md", "G2.md"]
    assert sorted(p.name for p in run.out.iterdir()) == ["fb", "grades.csv"]


# --------------------------------------------------------------------------- the command's time limit

def test_the_command_timeout_names_the_stage_and_exits_3(robodyn, run):
    # A key that takes seconds to solve (a composite plate whose tensor sympy factors: about
    # 5 s); --no-cache: an earlier test may have left it solved in the cache.
    slow_key = HERE.parent / "data" / "bodies" / "plate-with-bore.yaml"
    result = robodyn("check", str(run.answers), "--key", str(slow_key), "--timeout", "1",
                     "--gradebook", str(run.gradebook), "--no-cache")
    assert_clean_error(result, code=3, says="time limit of 1 s reached while solving plate-with-bore")
    assert result.stderr.count("error:") == 1
    assert not run.out.exists()


def test_a_timeout_while_grading_names_the_file_and_leaves_no_outputs(robodyn, run):
    # each answer spends about its 1 s diagnosis budget: a file of 13 takes far more than 4 s
    slow = "(" + " + ".join(f"m*a^{n % 5 + 1}*sin(b)^{n % 7 + 1}" for n in range(100)) + ")^2"
    items = ["mass", *(f"center_of_mass.{i}" for i in (1, 2, 3)),
             *(f"inertia_com.{i}.{j}" for i in (1, 2, 3) for j in (1, 2, 3))]
    files = []
    for n in range(3):
        files.append(run.answers / f"slow{n}.yaml")
        files[-1].write_text(f"student: {{id: S{n}}}\nanswers:\n  h-box:\n"
                             + "".join(f"    {item}: '{slow}'\n" for item in items), encoding="utf-8")
    result = robodyn("check", *map(str, files), "--key", str(KEY), "--timeout", "4", "--jobs", "2",
                     "--gradebook", str(run.gradebook), "--feedback", str(run.feedback))
    # with two workers, whichever file the batch was waiting for is the one named
    assert_clean_error(result, code=3, says="time limit of 4 s reached while grading ")
    assert any(f"while grading {file} " in result.stderr for file in files), result.stderr
    assert result.stderr.count("error:") == 1
    assert not run.out.exists()


def _children(pid: int) -> set[int]:
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.add(int(entry.name))
    return found


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
def test_workers_die_with_a_killed_check(run):
    import signal
    import subprocess
    import sys
    import time
    slow = "(" + " + ".join(f"m*a^{n % 5 + 1}*sin(b)^{n % 7 + 1}" for n in range(100)) + ")^2"
    for n in range(6):
        (run.answers / f"slow{n}.yaml").write_text(
            f"student: {{id: W{n}}}\nanswers:\n  h-box:\n" + "".join(
                f"    {item}: '{slow}'\n" for item in ("mass", "center_of_mass.1", "center_of_mass.2")),
            encoding="utf-8")
    check = subprocess.Popen([sys.executable, "-c", "from robodyn.cli.main import main; main()", "check",
                              str(run.answers), "--key", str(KEY), "--jobs", "2", "--timeout", "120"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        workers: set[int] = set()
        while time.monotonic() < deadline and len(workers) < 2 and check.poll() is None:
            workers = _children(check.pid)
            time.sleep(0.1)
        assert len(workers) >= 2, "the batch never started its workers"
        check.send_signal(signal.SIGKILL)   # no clean-up runs in the checking process
        check.wait()
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and any(Path(f"/proc/{w}").exists() for w in workers):
            time.sleep(0.1)
        survivors = [w for w in workers if Path(f"/proc/{w}").exists()
                     and "Z" not in (Path(f"/proc/{w}") / "stat").read_text().rsplit(")", 1)[1].split()[0]]
        assert survivors == [], f"worker processes {survivors} outlived the killed check"
    finally:
        if check.poll() is None:
            check.kill()
