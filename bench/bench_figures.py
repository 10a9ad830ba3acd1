"""Benchmark of the figures: the time to make each exercise's figure (geometry, drawing, label
placement, SVG and vector PDF), side by side with a peer in the same run: a default
matplotlib 3-D axes with the same scene's edges and frame arrows (the data-plot figure the
textbook figures replaced), saved to the same formats. Median of ``--runs`` runs, in
milliseconds. Not a test: nothing is asserted.

    .venv/bin/python bench/bench_figures.py [--runs 5]
"""

from __future__ import annotations

import argparse
import io
import statistics
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from robodyn.solvers.exercise.loader import load_exercise  # noqa: E402
from robodyn.solvers.figure_geometry import figure_scene  # noqa: E402
from robodyn.solvers.solve import solve  # noqa: E402
from robodyn.templates import figures  # noqa: E402

ROOT = Path(__file__).resolve().parents[1] / "exercises"
CASES = ["unidad05/u05-e08", "unidad05/u05-e09", "unidad05/u05-e10", "unidad05/u05-e11",
         "course/c04-hemisphere", "course/c06-disc-with-hole", "course/c10-rrr-standard-tool",
         "robots/puma560", "robots/panda"]


class _Unsolved:
    def __init__(self, exercise):
        self.exercise, self.results = exercise, {}


def _peer(solution, fmt: str) -> bytes:
    """A default 3-D axes (box, ticks, grid) with the scene's edges and frame axes."""
    scene = figure_scene(solution)
    figure = plt.figure(figsize=(4.8, 4.0))
    ax = figure.add_subplot(projection="3d")
    for solid in scene.solids:
        for edge in solid.edges:
            ax.plot(*edge.points.T, color="#555555")
    for path in scene.links:
        ax.plot(*path.T, color="#555555", linewidth=3)
    for frame in scene.frames:
        for column in range(3):
            ax.quiver(*frame.origin, *(0.2 * scene.size * frame.axes[:, column]))
        ax.text(*frame.origin, "{%s}" % frame.name, parse_math=False)
    buffer = io.BytesIO()
    figure.savefig(buffer, format=fmt)
    plt.close(figure)
    return buffer.getvalue()


def _median_ms(make, runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        make()
        times.append(time.perf_counter() - start)
    return 1000 * statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    runs = parser.parse_args().runs
    print(f"{'exercise':32} {'svg ms':>8} {'peer svg':>9} {'pdf ms':>8} {'peer pdf':>9} {'svg KiB':>8}")
    for case in CASES:
        exercise = load_exercise(ROOT / f"{case}.yaml")
        solution = solve(exercise) if exercise.kind == "body" else _Unsolved(exercise)
        svg = _median_ms(lambda: figures.figure_svg(solution), runs)
        peer_svg = _median_ms(lambda: _peer(solution, "svg"), runs)
        pdf = _median_ms(lambda: figures.figure_pdf(solution), runs)
        peer_pdf = _median_ms(lambda: _peer(solution, "pdf"), runs)
        size = len(figures.figure_svg(solution)) / 1024
        print(f"{case:32} {svg:8.0f} {peer_svg:9.0f} {pdf:8.0f} {peer_pdf:9.0f} {size:8.0f}")


if __name__ == "__main__":
    main()
