"""What each command spends importing, from ``python -X importtime``, beside ``import sympy``.

Every row runs one command as a child process under ``-X importtime`` and adds up the
"self" microseconds of every module it imported, grouped by top-level package: robodyn's
own modules, sympy (with mpmath), the CLI stack (typer, click, rich, shellingham,
pydantic), pyyaml, and the heavy renderers (matplotlib, numpy, jinja2, latex2mathml), with
the rest as ``other`` (the standard library). The floor row is ``python -c "import
sympy"``. A ``heavy`` column lists the heavy packages a command loaded: ``--help`` and
``validate`` must load none of sympy, matplotlib, numpy or jinja2 (tests/cli/test_startup.py
asserts that; this bench shows what it costs). Not a test: nothing is asserted.

    .venv/bin/python bench/bench_imports.py [--runs 3]
"""

from __future__ import annotations

import argparse
import re
import statistics
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
UNIT = ROOT / "exercises" / "unidad05"
ROBODYN = str(Path(sys.executable).parent / "robodyn")
GROUPS = {"robodyn": "robodyn", "sympy": "sympy", "mpmath": "sympy", "typer": "cli",
          "click": "cli", "rich": "cli", "shellingham": "cli", "pydantic": "cli",
          "pydantic_core": "cli", "yaml": "yaml", "_yaml": "yaml", "matplotlib": "heavy",
          "numpy": "heavy", "jinja2": "heavy", "markupsafe": "heavy", "latex2mathml": "heavy"}
HEAVY = ("sympy", "matplotlib", "numpy", "jinja2")
COLUMNS = ("robodyn", "sympy", "cli", "yaml", "heavy", "other")
LINE = re.compile(r"import time:\s+(\d+) \|\s+\d+ \|(\s*)(\S+)")


def rows() -> list[tuple[str, list[str]]]:
    solve = lambda *args: [ROBODYN, "solve", *args, "--no-cache"]
    return [
        ("floor-sympy", ["-c", "import sympy"]),
        ("help", [ROBODYN, "--help"]),
        ("validate", [ROBODYN, "validate", *map(str, sorted(UNIT.glob("u05-e*.yaml")))]),
        ("solve e08", solve(str(UNIT / "u05-e08.yaml"))),
        ("solve e11", solve(str(UNIT / "u05-e11.yaml"))),
        ("puma json", solve(str(ROOT / "exercises" / "robots" / "puma560.yaml"), "--format", "json")),
    ]


def imports(command: list[str]) -> tuple[dict[str, float], set[str]]:
    """Milliseconds of import per group, and the top-level packages imported."""
    done = subprocess.run([sys.executable, "-X", "importtime", *command], cwd=ROOT,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    totals: dict[str, float] = defaultdict(float)
    packages: set[str] = set()
    for line in done.stderr.splitlines():
        match = LINE.match(line)
        if not match:
            continue
        package = match.group(3).split(".")[0]
        packages.add(package)
        totals[GROUPS.get(package, "other")] += int(match.group(1)) / 1000
    return totals, packages


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    print(f"import time in ms (sum of -X importtime's self times), median of {args.runs} runs")
    print(f"{'row':<12} {'total':>7} " + " ".join(f"{c:>8}" for c in COLUMNS) + "  heavy packages loaded")
    for name, command in rows():
        samples = [imports(command) for _ in range(args.runs)]
        medians = {c: statistics.median(s[0].get(c, 0.0) for s in samples) for c in COLUMNS}
        loaded = sorted(p for p in HEAVY if p in samples[0][1])
        total = sum(medians.values())
        print(f"{name:<12} {total:7.1f} " + " ".join(f"{medians[c]:8.1f}" for c in COLUMNS)
              + f"  {', '.join(loaded) or 'none'}", flush=True)


if __name__ == "__main__":
    main()
