"""Benchmark of `robodyn check`: 300 answer files × 20 items, the way a class hands them in.

Generates the files in a temporary folder from robodyn's own keys of the seed's exercises
8, 9 and 10, with realistic variations per item (right in plain syntax, right in LaTeX,
right with decimals, and wrong: a term missing, a sign, a factor 2, l3 for L3), then times
the batch with 1 and with N processes and prints a table. Not a test: nothing is asserted.

    .venv/bin/python bench/bench_check.py [--files 300] [--jobs 2]
"""

from __future__ import annotations

import argparse
import random
import tempfile
import time
from collections import Counter
from pathlib import Path

import sympy as sp
import yaml

from robodyn.solvers.checking import check_batch, load_keys
from robodyn.solvers.checking.targets import resolve
from robodyn.templates.notation import latex

EXERCISES = Path(__file__).resolve().parent.parent / "exercises" / "unidad05"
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--files", type=int, default=300)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()

    start = time.perf_counter()
    keys = load_keys([EXERCISES / f"{name}.yaml" for name in ITEMS])
    solve_seconds = time.perf_counter() - start
    rows = [("solve 3 keys (once)", f"{solve_seconds:.2f} s", "")]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        styles = generate(folder, keys, args.files)
        items = sum(styles.values())
        for jobs in sorted({1, args.jobs}):
            start = time.perf_counter()
            report = check_batch([folder], keys, jobs=jobs)
            seconds = time.perf_counter() - start
            verdicts = Counter(item.verdict for s in report.students for item in s.items)
            rows.append((f"check {args.files} files × {items // args.files} items, --jobs {jobs}",
                         f"{seconds:.2f} s", f"{items / seconds:.0f} items/s; " +
                         ", ".join(f"{v} {verdicts[v]}" for v in ("correct", "partial", "incorrect", "invalid"))))
    rows.append(("answer styles", "", ", ".join(f"{k} {v}" for k, v in sorted(styles.items()))))
    width = max(len(r[0]) for r in rows)
    print(f"{'task'.ljust(width)}  {'time':>9}  notes")
    for task, seconds, notes in rows:
        print(f"{task.ljust(width)}  {seconds:>9}  {notes}")


if __name__ == "__main__":
    main()
