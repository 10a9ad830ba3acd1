"""Benchmark of `robodyn check`: whole commands with and without the solution cache, and
300 answer files × 20 items, the way a class hands them in.

First table (``--part commands``): ``robodyn check exercises/unidad05/source-answers.yaml
--key exercises/unidad05`` as whole processes, CPU (user + system, of the process and its
workers) and wall time, the median of ``--runs`` runs of each: cold (an empty cache
folder, so all 11 keys are solved and stored), warm (the same folder again: every key from
the cache) and, as the peer in the same run, ``--no-cache`` (what every run cost before
the cache). Each run has a ``ROBODYN_CACHE_DIR`` of its own; the user's cache is untouched.

Second table (``--part batch``): generates the files in a temporary folder from robodyn's
own keys of the seed's exercises 8, 9 and 10, with realistic variations per item (right in
plain syntax, right in LaTeX, right with decimals, and wrong: a term missing, a sign, a
factor 2, l3 for L3), then times the batch with 1 and with N processes. Not a test:
nothing is asserted.

Third table (``--part class``): a class of ``--students`` (100) checked as whole processes
with a warm cache, the way a teacher runs it: the students' YAML files with the item
gradebook, the same with the Moodle gradebook, and the same answers as one LMS quiz export
(one row per student, one column per item) read through ``--columns`` with the Canvas
gradebook. The floor, in the same run: the same command for one student's file (starting
Python, importing robodyn, reading the 3 keys from the cache, one file graded).

    .venv/bin/python bench/bench_check.py [--part all|commands|batch|class] [--runs 3] [--files 300] [--jobs 2] [--students 100]
"""

from __future__ import annotations

import argparse
import csv
import os
import random
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import sympy as sp
import yaml

from robodyn.solvers.checking import check_batch, load_keys
from robodyn.solvers.checking.targets import resolve
from robodyn.templates.notation import latex

ROOT = Path(__file__).resolve().parent.parent
EXERCISES = ROOT / "exercises" / "unidad05"
ITEMS = {
    "u05-e10": ["tau.1", "tau.2", "tau.3", "M", "M.1.1", "M.1.2", "M.2.2", "M.3.3", "C", "C.1.2",
                "G", "G.2"],
    "u05-e09": ["inertia.1", "inertia.1.1.1", "center_of_mass", "numeric.mass", "numeric.inertia.1"],
    "u05-e08": ["inertia.1", "inertia.1.1.2", "center_of_mass"],
}


def plain(value) -> str:
    if isinstance(value, sp.MatrixBase):
        return "[" + ", ".join("[" + ", ".join(plain(x) for x in value.row(i)) + "]"
                               for i in range(value.rows)) + "]"
    return sp.sstr(value)


def decimals(value):
    if isinstance(value, sp.MatrixBase):
        return value.applyfunc(decimals)
    return value.xreplace({r: sp.Float(r, 15) for r in value.atoms(sp.Rational) if not r.is_Integer})


def wrong(value, key, rng: random.Random):
    """The key with one typical slip."""
    if isinstance(value, sp.MatrixBase):
        entries = list(value)
        index = rng.randrange(len(entries))
        entries[index] = wrong(entries[index], key, rng)
        return sp.ImmutableMatrix(value.rows, value.cols, entries)
    slip = rng.choice(["drop", "sign", "double", "swap"])
    terms = sp.Add.make_args(sp.expand(value))
    if slip == "drop" and len(terms) > 1:
        return sp.Add(*terms[1:])
    if slip == "swap" and {"L3", "l3"} <= set(key.symbols):
        L3, l3 = key.symbols["L3"], key.symbols["l3"]
        if value.has(L3):
            return value.xreplace({L3: l3})
    if slip == "double":
        return 2 * value
    return -value + 1 if value == 0 else -value


def answer_text(key, item: str, rng: random.Random) -> tuple[str, str]:
    target = resolve(key, item)
    value = target.value
    if target.numeric:
        number = value.applyfunc(lambda x: sp.Float(x, 6)) if isinstance(value, sp.MatrixBase) else sp.Float(value, 6)
        unit = "g*mm^2" if "inertia" in item else "g"
        return ("right", f"{plain(number)} {unit}") if rng.random() < 0.8 else ("wrong", f"{plain(number * 1000)} {unit}")
    style = rng.choices(["plain", "latex", "decimal", "wrong"], weights=[3, 3, 2, 2])[0]
    if style == "latex":
        return style, latex(value)
    if style == "decimal":
        return style, plain(decimals(value))
    if style == "wrong":
        return style, plain(wrong(value, key, rng))
    return style, plain(value)


def generate(folder: Path, keys, files: int, seed: int = 2016) -> Counter:
    rng = random.Random(seed)
    styles: Counter = Counter()
    for n in range(files):
        answers: dict = {}
        for exercise, items in ITEMS.items():
            answers[exercise] = {}
            for item in items:
                style, text = answer_text(keys[exercise], item, rng)
                styles[style] += 1
                answers[exercise][item] = text
        data = {"student": {"id": f"S{n:03d}", "name": f"Student {n}"}, "answers": answers}
        (folder / f"S{n:03d}.yaml").write_text(yaml.safe_dump(data, allow_unicode=True, width=10_000),
                                               encoding="utf-8")
    return styles


def timed_command(args: list[str], cache_dir: Path) -> tuple[float, float]:
    """CPU seconds (user + system of the process and its children) and wall seconds of
    ``robodyn ARGS`` run as a process of its own with ``cache_dir`` as its cache."""
    command = [sys.executable, "-c", "from robodyn.cli.main import main; main()", *args]
    env = {**os.environ, "ROBODYN_CACHE_DIR": str(cache_dir)}
    env.pop("ROBODYN_CACHE_DEBUG", None)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    completed = subprocess.run(command, cwd=ROOT, env=env, stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if completed.returncode != 0:
        raise SystemExit(f"robodyn {' '.join(args)} failed:\n{completed.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall


def command_rows(runs: int) -> list[tuple[str, str, str]]:
    """Cold, warm and --no-cache runs of one check, interleaved so they share the machine."""
    args = ["check", "exercises/unidad05/source-answers.yaml", "--key", "exercises/unidad05"]
    times: dict[str, list[tuple[float, float]]] = {"cold": [], "warm": [], "no-cache": []}
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(runs):
            cache_dir = Path(tmp) / f"run{run}"
            times["cold"].append(timed_command(args, cache_dir))         # empty folder: solves, stores
            times["warm"].append(timed_command(args, cache_dir))         # the same folder: hits
            times["no-cache"].append(timed_command([*args, "--no-cache"], cache_dir))
    targets = {"cold": "target < 15 s", "warm": "target < 3 s", "no-cache": "peer: solves every key"}
    rows = []
    for name, measured in times.items():
        cpu = statistics.median(c for c, _ in measured)
        wall = statistics.median(w for _, w in measured)
        rows.append((f"robodyn check source-answers --key unidad05, {name}",
                     f"{wall:.2f} s", f"CPU {cpu:.2f} s; median of {runs}; {targets[name]}"))
    return rows


def batch_rows(files: int, jobs: int) -> list[tuple[str, str, str]]:
    start = time.perf_counter()
    keys = load_keys([EXERCISES / f"{name}.yaml" for name in ITEMS], cache=False)
    solve_seconds = time.perf_counter() - start
    rows = [("solve 3 keys (once, no cache)", f"{solve_seconds:.2f} s", "")]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        styles = generate(folder, keys, files)
        items = sum(styles.values())
        for n in sorted({1, jobs}):
            start = time.perf_counter()
            report = check_batch([folder], keys, jobs=n)
            seconds = time.perf_counter() - start
            verdicts = Counter(item.verdict for s in report.students for item in s.items)
            rows.append((f"check {files} files × {items // files} items, --jobs {n}",
                         f"{seconds:.2f} s", f"{items / seconds:.0f} items/s; " +
                         ", ".join(f"{v} {verdicts[v]}" for v in ("correct", "partial", "incorrect", "invalid"))))
    rows.append(("answer styles", "", ", ".join(f"{k} {v}" for k, v in sorted(styles.items()))))
    return rows


def _lms_export(folder: Path, answer_folder: Path) -> tuple[Path, Path]:
    """The YAML answers of ``answer_folder`` as one LMS quiz export and its column map."""
    columns = [(exercise, item, f"Response {n}") for n, (exercise, item) in
               enumerate(((e, i) for e, items in ITEMS.items() for i in items), 1)]
    export = folder / "quiz.csv"
    with open(export, "w", encoding="utf-8", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["Surname", "First name", "ID number", "Email address", *(c for _, _, c in columns)])
        for path in sorted(answer_folder.glob("*.yaml")):
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
            answers = data["answers"]
            writer.writerow(["Student", data["student"]["name"], data["student"]["id"],
                             f"{data['student']['id']}@example.org",
                             *(answers[exercise][item] for exercise, item, _ in columns)])
    column_map = folder / "map.yaml"
    column_map.write_text(yaml.safe_dump({
        "student_id": "ID number", "name": ["First name", "Surname"], "email": "Email address",
        "items": {column: {"exercise": exercise, "item": item} for exercise, item, column in columns}}),
        encoding="utf-8")
    return export, column_map


def class_rows(students: int, runs: int, jobs: int) -> list[tuple[str, str, str]]:
    """A class checked as whole processes (warm cache), next to the one-student floor."""
    keys = load_keys([EXERCISES / f"{name}.yaml" for name in ITEMS], cache=False)
    key_args = [arg for name in ITEMS for arg in ("--key", str(EXERCISES / f"{name}.yaml"))]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        answers = folder / "answers"
        answers.mkdir()
        styles = generate(answers, keys, students)
        export, column_map = _lms_export(folder, answers)
        one = folder / "one"
        one.mkdir()
        first = sorted(answers.glob("*.yaml"))[0]
        (one / first.name).write_bytes(first.read_bytes())
        cache = folder / "cache"
        gradebook = str(folder / "grades.csv")
        jobs_args = ["--jobs", str(jobs)]
        commands = {
            "floor: 1 student's file, item gradebook": ["check", str(one), *key_args, "--gradebook", gradebook, *jobs_args],
            f"{students} YAML files, item gradebook (csv)": ["check", str(answers), *key_args, "--gradebook", gradebook, *jobs_args],
            f"{students} YAML files, --gradebook-format moodle": ["check", str(answers), *key_args, "--gradebook", gradebook,
                                                                "--gradebook-format", "moodle", *jobs_args],
            f"1 LMS export of {students} rows, --columns, canvas": ["check", str(export), "--columns", str(column_map),
                                                                   *key_args, "--gradebook", gradebook,
                                                                   "--gradebook-format", "canvas", *jobs_args],
        }
        timed_command(next(iter(commands.values())), cache)    # fills the cache: every run below is warm
        times: dict[str, list[tuple[float, float]]] = {name: [] for name in commands}
        for _ in range(runs):
            for name, args in commands.items():
                times[name].append(timed_command(args, cache))
    items = sum(styles.values()) // students
    rows = []
    for name, measured in times.items():
        wall = statistics.median(w for _, w in measured)
        cpu = statistics.median(c for c, _ in measured)
        target = "" if name.startswith("floor") else "; target < 15 s"
        rows.append((f"check {name}", f"{wall:.2f} s", f"CPU {cpu:.2f} s; {items} items a student; "
                                                       f"--jobs {jobs}; median of {runs}{target}"))
    return rows


def print_table(rows: list[tuple[str, str, str]]) -> None:
    width = max(len(r[0]) for r in rows)
    print(f"{'task'.ljust(width)}  {'wall':>9}  notes")
    for task, seconds, notes in rows:
        print(f"{task.ljust(width)}  {seconds:>9}  {notes}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--part", choices=("all", "commands", "batch", "class"), default="all")
    parser.add_argument("--runs", type=int, default=3, help="runs of each command (the median is shown)")
    parser.add_argument("--files", type=int, default=300)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--students", type=int, default=100, help="the class of --part class")
    args = parser.parse_args()

    if args.part in ("all", "commands"):
        print_table(command_rows(args.runs))
    if args.part == "all":
        print()
    if args.part in ("all", "batch"):
        print_table(batch_rows(args.files, args.jobs))
    if args.part == "all":
        print()
    if args.part in ("all", "class"):
        print_table(class_rows(args.students, args.runs, args.jobs))


if __name__ == "__main__":
    main()
