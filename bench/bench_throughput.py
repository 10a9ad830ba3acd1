"""Throughput of exported τ code against Pinocchio's rnea, one process, one table.

Puma 560 (exercises/robots/puma560.yaml) exported to NumPy and to C (gcc -O2), evaluated
over 10^5 random states:
- NumPy module, one batched call on (B, 6) arrays (the module works through the batch in
  cache-sized chunks itself), and one call per state for the single-state overhead;
- C, a loop over the states inside C (a small driver compiled with the export), i.e. the
  cost of one ``robodyn_tau`` call without any Python around it;
- Pinocchio ``pin.rnea`` called per state from a Python loop (binding overhead included)
  on the same robot built by tests/oracles/pinocchio_dh.py; its C++ cost per call is that
  time minus a Python-loop-with-a-trivial-binding-call baseline (reported as an estimate).
- the NumPy module's single-state path: one state (an array of N) runs a plain-float
  kernel (``math``), so its row is the per-call cost a one-state user pays.
Every row is the best of five runs, timed in CPU seconds of this process (Python's
``time.process_time``, the C loop's ``CLOCK_PROCESS_CPUTIME_ID``), so that other work on a
shared machine does not count. Run: ``python bench/bench_throughput.py [--states 100000]``.
"""

from __future__ import annotations

import argparse
import ctypes
import importlib.util
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

DRIVER = r"""
#include <time.h>
#include "robot.h"
double robodyn_bench_loop(const double *q, const double *qd, const double *qdd, double *tau, long count)
{
    struct timespec start, stop;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &start);
    for (long k = 0; k < count; ++k)
        robodyn_tau(q + 6 * k, qd + 6 * k, qdd + 6 * k, tau + 6 * k);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &stop);
    return (stop.tv_sec - start.tv_sec) + 1e-9 * (stop.tv_nsec - start.tv_nsec);
}
"""


REPEATS = 5


def best_of(run) -> float:
    """The least CPU time of REPEATS runs of ``run()`` (the others were disturbed)."""
    times = []
    for _ in range(REPEATS):
        start = time.process_time()
        run()
        times.append(time.process_time() - start)
    return min(times)


def _pointer(array: np.ndarray):
    return array.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=100_000)
    args = parser.parse_args()
    import pinocchio as pin
    from oracles.arms import PUMA   # the Robotics Toolbox table typed for the tests
    from oracles.pinocchio_dh import build_model, inverse_dynamics
    from robodyn.solvers.export.c import c_sources
    from robodyn.solvers.export.python import python_module
    from robodyn.solvers.robots.cse import fast_model
    from robodyn.solvers.exercise.loader import load_exercise

    problem = load_exercise(ROOT / "exercises" / "robots" / "puma560.yaml").problem
    model = fast_model(problem.robot, problem.values)
    B = args.states
    rng = np.random.default_rng(0)
    q, qd, qdd = (np.ascontiguousarray(rng.uniform(-2, 2, size=(B, 6))) for _ in range(3))
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        (folder / "puma.py").write_text(python_module(model))
        spec = importlib.util.spec_from_file_location("puma_bench", folder / "puma.py")
        puma = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(puma)
        code, header = c_sources(model, "robot.h")
        (folder / "robot.c").write_text(code + DRIVER.replace('#include "robot.h"', ""))
        (folder / "robot.h").write_text(header)
        subprocess.run(["gcc", "-O2", "-std=c99", "-Wall", "-Werror", "-D_POSIX_C_SOURCE=199309L",
                        "-shared", "-fPIC", "-o", str(folder / "librobot.so"),
                        str(folder / "robot.c"), "-lm"], check=True)
        library = ctypes.CDLL(str(folder / "librobot.so"))
        library.robodyn_bench_loop.restype = ctypes.c_double

        tau_numpy = puma.tau(q, qd, qdd)
        rows.append((f"robodyn NumPy, one batched call (chunks of {puma.CHUNK} inside)",
                     best_of(lambda: puma.tau(q, qd, qdd))))
        # One NumPy call per state: the per-call cost a single-state user pays.
        few = min(B, 2_000)
        rows.append((f"robodyn NumPy, one call per state (first {few})",
                     best_of(lambda: [puma.tau(q[k], qd[k], qdd[k]) for k in range(few)]) * B / few))

        tau_c = np.zeros((B, 6))
        rows.append(("robodyn C, loop in C", min(
            library.robodyn_bench_loop(_pointer(q), _pointer(qd), _pointer(qdd), _pointer(tau_c),
                                       ctypes.c_long(B)) for _ in range(REPEATS))))

        pin_model = build_model(PUMA)
        data = pin_model.createData()
        tau_pin = np.empty((B, 6))

        def pinocchio_loop():
            for k in range(B):
                tau_pin[k] = pin.rnea(pin_model, data, q[k], qd[k], qdd[k])

        def baseline_loop():
            for k in range(B):
                pin_model.nq   # a trivial binding access: the loop's own overhead

        pin_time = best_of(pinocchio_loop)
        rows.append(("Pinocchio rnea, Python loop", pin_time))
        baseline = best_of(baseline_loop)
        rows.append(("Pinocchio rnea, C++ estimate (loop minus baseline)", max(pin_time - baseline, 1e-12)))

    error = max(np.abs(tau_numpy - tau_pin).max(), np.abs(tau_c - tau_pin).max())
    check = inverse_dynamics(PUMA, q[0], qd[0], qdd[0])
    assert np.allclose(tau_numpy[0], check, atol=1e-9), "exported code disagrees with Pinocchio"
    reference = pin_time
    print(f"Puma 560, {B} states; max |tau - Pinocchio| = {error:.2e}")
    print("| code | total | per state | states/s | vs Pinocchio (Python loop) |")
    print("|---|---|---|---|---|")
    for label, seconds in rows:
        print(f"| {label} | {seconds:.4f} s | {1e6 * seconds / B:.3f} µs | {B / seconds:,.0f} "
              f"| {reference / seconds:.1f}× |")


if __name__ == "__main__":
    main()
