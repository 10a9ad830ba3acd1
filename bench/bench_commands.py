"""Benchmark of robodyn's commands as whole processes, each beside its floor in the same run.

Every row is one command run as a child process: its CPU time (user + system of the child
and everything it waits for: pdflatex too) from ``resource.getrusage(RUSAGE_CHILDREN)``
before and after, and its wall time, the median of ``--runs`` runs. The floors are
``python -c "import typer"`` (what ``--help`` could cost) and ``python -c "import sympy"``
(what any solving command pays first); the ratio column divides a row's CPU time by its
floor's. Rows where the solution cache applies run twice: ``cold`` (an empty
``ROBODYN_CACHE_DIR`` before each run, so everything is solved and stored) and ``warm``
(the same folder again, every solution read). The user's own cache is never touched. The
target column is issue 15's (CPU seconds, but wall for the PDF and the main job, which wait
for TeX). Not a test: nothing is asserted.

    .venv/bin/python bench/bench_commands.py [--runs 3] [--rows help,validate,...] [--out FOLDER]

Rows: floor-typer, floor-sympy, help, validate, e08 ... e11 (``solve`` of a Unit 05 file),
puma, panda (``solve --format json``), check (one answer file against the Unit 05 key),
pdf (the Unit 05 set to PDF), main (``tasks.py main``'s render: 8 documents, one process).
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
UNIT = ROOT / "exercises" / "unidad05"
ROBOTS = ROOT / "exercises" / "robots"
BIN = Path(sys.executable).parent
ROBODYN = str(BIN / "robodyn")
PY = sys.executable
TITLES = {"es": "Cinemática y dinámica de robots manipuladores: respuestas de ejercicios, Unidad 05",
          "en": "Kinematics and dynamics of robot manipulators: answers to the Unit 05 exercises"}


def _main_job(out: Path) -> list[str]:
    outputs = [out / "unidad05-{lang}.html", out / "unidad05-{lang}" / "unidad05.md",
               out / "unidad05-{lang}-tex" / "unidad05.tex", out / "unidad05-{lang}.pdf"]
    return [ROBODYN, "render", str(UNIT), "--lang", "es,en", "--title", TITLES["es"],
            "--title", TITLES["en"], *(arg for path in outputs for arg in ("-o", str(path)))]


def rows(out: Path) -> list[tuple[str, list[str], str | None, str, bool]]:
    """(name, command, floor row, target, cached) of every row."""
    solve = lambda name: [ROBODYN, "solve", str(UNIT / f"u05-{name}.yaml")]
    return [
        ("floor-typer", [PY, "-c", "import typer"], None, "", False),
        ("floor-sympy", [PY, "-c", "import sympy"], None, "", False),
        ("help", [ROBODYN, "--help"], "floor-typer", "<= 0.3 s", False),
        ("validate", [ROBODYN, "validate", *map(str, sorted(UNIT.glob("u05-e*.yaml")))], "floor-sympy", "", False),
        ("e08", solve("e08"), "floor-sympy", "<= 1.5 s", True),
        ("e09", solve("e09"), "floor-sympy", "<= 1.5 s", True),
        ("e10", solve("e10"), "floor-sympy", "<= 1.5 s", True),
        ("e11", solve("e11"), "floor-sympy", "<= 3 s", True),
        ("puma", [ROBODYN, "solve", str(ROBOTS / "puma560.yaml"), "--format", "json"], "floor-sympy", "<= 1.0 s", True),
        ("panda", [ROBODYN, "solve", str(ROBOTS / "panda.yaml"), "--format", "json"], "floor-sympy", "<= 2 s", True),
        ("check", [ROBODYN, "check", str(UNIT / "source-answers.yaml"), "--key", str(UNIT)], "floor-sympy",
         "<= 2 s warm", True),
        ("pdf", [ROBODYN, "render", str(UNIT), "--format", "pdf", "-o", str(out / "unit05.pdf")], "floor-sympy",
         "<= 10 s wall", True),
        ("main", _main_job(out / "main"), "floor-sympy", "<= 45 s wall", True),
    ]


def timed(command: list[str], env: dict[str, str]) -> tuple[float, float]:
    """(CPU seconds of the child and its children, wall seconds) of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode not in (0, 1):     # check exits 1 when some answers could not be used
        raise SystemExit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr.decode()[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall


def measure(command: list[str], runs: int, cache: Path | None, warm: bool) -> tuple[float, float]:
    """Median (CPU, wall) of ``runs`` runs; ``cache``: the run's own cache folder, emptied
    before each run unless ``warm`` (then filled once first)."""
    env = dict(os.environ)
    if cache is not None:
        env["ROBODYN_CACHE_DIR"] = str(cache)
        if warm:
            shutil.rmtree(cache, ignore_errors=True)
            timed(command, env)
    cpus, walls = [], []
    for _ in range(runs):
        if cache is not None and not warm:
            shutil.rmtree(cache, ignore_errors=True)
        cpu, wall = timed(command, env)
        cpus.append(cpu)
        walls.append(wall)
    return statistics.median(cpus), statistics.median(walls)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--rows", default="", help="comma-separated row names (default: all)")
    parser.add_argument("--out", type=Path, default=None, help="folder for the documents (default: a temporary one)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="robodyn-bench-") as work:
        out = args.out or Path(work) / "out"
        table = rows(out)
        wanted = set(filter(None, args.rows.split(","))) or {name for name, *_ in table}
        wanted |= {floor for name, _, floor, _, _ in table if name in wanted and floor}
        floors: dict[str, float] = {}
        print(f"whole processes, median of {args.runs} runs; CPU = user + system of the process and its "
              f"children; load average at start {os.getloadavg()[0]:.2f}")
        print(f"{'row':<12} {'cache':<6} {'CPU s':>7} {'wall s':>7} {'× floor':>8}  {'floor':<12} target")
        for name, command, floor, target, cached in table:
            if name not in wanted:
                continue
            variants = [("cold", False), ("warm", True)] if cached else [("-", False)]
            for label, warm in variants:
                cache = Path(work) / "cache" / name if cached else None
                cpu, wall = measure(command, args.runs, cache, warm)
                if floor is None:
                    floors[name] = cpu
                ratio = f"{cpu / floors[floor]:8.1f}" if floor in floors and floors[floor] else f"{'':>8}"
                print(f"{name:<12} {label:<6} {cpu:7.2f} {wall:7.2f} {ratio}  {floor or '':<12} {target}",
                      flush=True)


if __name__ == "__main__":
    main()
