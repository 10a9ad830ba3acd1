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

    .venv/bin/python bench/bench_check.py [--part all|commands|batch] [--runs 3] [--files 300] [--jobs 2]
"""

from __future__ import annotations

import argparse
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


def print_table(rows: list[tuple[str, str, str]]) -> None:
    width = max(len(r[0]) for r in rows)
    print(f"{'task'.ljust(width)}  {'wall':>9}  notes")
    for task, seconds, notes in rows:
        print(f"{task.ljust(width)}  {seconds:>9}  {notes}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--part", choices=("all", "commands", "batch"), default="all")
    parser.add_argument("--runs", type=int, default=3, help="runs of each command (the median is shown)")
    parser.add_argument("--files", type=int, default=300)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()

    if args.part in ("all", "commands"):
        print_table(command_rows(args.runs))
    if args.part == "all":
        print()
    if args.part in ("all", "batch"):
        print_table(batch_rows(args.files, args.jobs))


if __name__ == "__main__":
    main()
