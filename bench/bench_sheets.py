"""Benchmark of per-student variants: `robodyn sheets` for a class, and `check --variants`.

First table (``--part sheets``): 100 students x 4 exercises with variants (the seed's cone
and PRR robot of exercises 9 and 10, each twice under another id, so every exercise draws
its own numbers and figures), PDF: the whole `robodyn sheets` command as a process, wall
time, with a fresh solution cache (each exercise solved once, symbolically). The floor in
the same run: one plain `robodyn render` of the same 4 exercises to PDF (one solution set:
what a class cost before, for one shared sheet).

Second table (``--part check``): answers of the same 100 students (numeric items: the cone's
mass and inertias, the robot's tau at the state), 80 % right for their own numbers, 10 %
with a neighbour's numbers, 10 % just wrong; `check --variants` (each student's key from the
one symbolic solve, then copy detection) against the peer in the same run: `check` of the
same files against the shared key (no variants). Both as whole processes, warm cache.

Wall and CPU time (user + system of the command and its children: TeX, poppler, workers).
Not a test: nothing is asserted.

    .venv/bin/python bench/bench_sheets.py [--part all|sheets|check] [--students 100]
"""

from __future__ import annotations

import argparse
import os
import random
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VARIANTS = ROOT / "exercises" / "variants"
NAMES = ["Lucía", "Martín", "Zoë", "Hugo", "Sofía", "Álvaro", "Noelia", "Iñaki", "João", "Claire"]
ITEMS = {"body": ["numeric.mass", "numeric.inertia.1.1.1", "numeric.inertia.1.3.3"],
         "robot": ["numeric.tau.1", "numeric.tau.2", "numeric.tau.3"]}


def exercises(folder: Path) -> list[Path]:
    """The 4 exercises: exercises 9 and 10 with variants, and a copy of each under another id."""
    paths = []
    for name, kind in (("u05-e09-variants.yaml", "body"), ("u05-e10-variants.yaml", "robot")):
        text = (VARIANTS / name).read_text(encoding="utf-8")
        for suffix in ("", "b"):
            path = folder / (name.replace(".yaml", f"{suffix}.yaml"))
            path.write_text(text.replace("id: u05-e09v", f"id: u05-e09v{suffix}")
                            .replace("id: u05-e10v", f"id: u05-e10v{suffix}"), encoding="utf-8")
            paths.append(path)
    return paths


def roster(folder: Path, students: int) -> Path:
    path = folder / "class.csv"
    lines = ["student_id,name"] + [f"S{n:03d},{NAMES[n % len(NAMES)]} Estudiante {n}" for n in range(students)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(args: list[str], cache: Path) -> tuple[float, float]:
    """(wall, CPU) seconds of one robodyn command as a process; CPU counts its children
    (TeX, poppler, worker processes): on a machine shared with other work the wall time
    grows, the CPU time does not."""
    env = {**os.environ, "ROBODYN_CACHE_DIR": str(cache)}
    command = [sys.executable, "-c", "from robodyn.cli.main import main; main()", *args]
    cpu = _children_cpu()
    started = time.perf_counter()
    result = subprocess.run(command, env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - started
    if result.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(args[:2])} failed:\n{result.stderr}")
    return elapsed, _children_cpu() - cpu


def sheets_rows(folder: Path, students: int) -> list[tuple[str, str, str]]:
    paths = [str(p) for p in exercises(folder)]
    class_csv = roster(folder, students)
    cache = folder / "cache-sheets"
    sheets = timed(["sheets", *paths, "--roster", str(class_csv), "--seed", "bench", "-o",
                    str(folder / "sheets")], cache)
    pages = len(list((folder / "sheets").glob("S*.pdf")))
    render = timed(["render", *paths, "-f", "pdf", "-o", str(folder / "plain.pdf")], folder / "cache-render")
    return [(f"sheets: {students} students x 4 exercises, PDF (cold cache)", f"{sheets[0]:.1f} s",
             f"{sheets[1]:.1f} s", f"{pages} sheets + key.pdf + variants.json; target < 60 s"),
            ("floor: one render of the 4 exercises, PDF (cold cache)", f"{render[0]:.1f} s",
             f"{render[1]:.1f} s", "one shared solution set")]


def answers(folder: Path, students: int, variants: Path, paths: list[Path]) -> Path:
    """One YAML answer file per student, from each student's own key (and a neighbour's)."""
    from robodyn.solvers.checking.targets import resolve
    from robodyn.solvers.checking.variant_keys import load_variant_keys
    keys = load_variant_keys(paths, variants).students
    ids = sorted(keys)
    rng = random.Random(2026)
    out = folder / "answers"
    out.mkdir()
    for n, student in enumerate(ids):
        neighbour = ids[(n + 1) % len(ids)]
        lines = [f"student: {{id: {student}, name: \"{NAMES[n % len(NAMES)]}\"}}", "answers:"]
        for exercise, key in keys[student].items():
            items = []
            for item in ITEMS[key.kind]:
                luck = rng.random()
                source = keys[neighbour][exercise] if 0.8 <= luck < 0.9 else key
                value = float(resolve(source, item).value) * (1.5 if luck >= 0.9 else 1.0)
                items.append(f"{item}: \"{value:.6g}\"")
            lines.append(f"  {exercise}: {{{', '.join(items)}}}")
        (out / f"{student}.yaml").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return out


def check_rows(folder: Path, students: int) -> list[tuple[str, str, str]]:
    paths = exercises(folder)
    class_csv = roster(folder, students)
    cache = folder / "cache-check"
    timed(["sheets", *map(str, paths), "--roster", str(class_csv), "--seed", "bench", "-o",
           str(folder / "out"), "--format", "html"], cache)
    variants = folder / "out" / "variants.json"
    os.environ["ROBODYN_CACHE_DIR"] = str(cache)
    files = answers(folder, students, variants, paths)
    keys = [arg for path in paths for arg in ("--key", str(path))]
    timed(["check", str(files), *keys, "--format", "json"], cache)   # warm the cache
    with_variants = timed(["check", str(files), *keys, "--variants", str(variants), "--format", "json"], cache)
    plain = timed(["check", str(files), *keys, "--format", "json"], cache)
    count = sum(len(ITEMS[k]) for k in ("body", "robot")) * 2
    return [(f"check --variants: {students} students x {count} numeric items", f"{with_variants[0]:.1f} s",
             f"{with_variants[1]:.1f} s", "own keys + copy detection; target < 15 s"),
            ("peer: check of the same files, shared key", f"{plain[0]:.1f} s", f"{plain[1]:.1f} s",
             "no variants")]


def print_table(rows: list[tuple[str, str, str, str]]) -> None:
    width = max(len(row[0]) for row in rows)
    print(f"{'task'.ljust(width)}  {'wall':>8}  {'CPU':>8}  notes")
    for task, wall, cpu, notes in rows:
        print(f"{task.ljust(width)}  {wall:>8}  {cpu:>8}  {notes}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--part", choices=("all", "sheets", "check"), default="all")
    parser.add_argument("--students", type=int, default=100)
    args = parser.parse_args()
    print(f"cpus: {os.cpu_count()}, load average before: {os.getloadavg()[0]:.1f}")
    with tempfile.TemporaryDirectory(prefix="robodyn-bench-sheets-") as work:
        folder = Path(work)
        if args.part in ("all", "sheets"):
            (folder / "a").mkdir()
            print_table(sheets_rows(folder / "a", args.students))
            print()
        if args.part in ("all", "check"):
            (folder / "b").mkdir()
            print_table(check_rows(folder / "b", args.students))


if __name__ == "__main__":
    main()
