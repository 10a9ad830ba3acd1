"""robodyn run as a user runs it: a separate process, bounded in CPU time, memory and wall
time, so that a case that hangs or balloons fails its test instead of CI.

``run_robodyn("validate", path)`` returns the finished process (``returncode``, ``stdout``,
``stderr``; text). A process that outlives its wall-time bound is killed (with its whole
process group) and the test fails saying so.
"""

from __future__ import annotations

import os
import resource
import signal
import subprocess
import sys
from pathlib import Path

import pytest

CPU_SECONDS = 120            # per process
MEMORY_BYTES = 3 * 2 ** 30   # address space per process
WALL_SECONDS = 180


def _limits(cpu_seconds: int, memory_bytes: int):
    def apply() -> None:
        os.setsid()   # its own process group, so a kill reaches its children (pdflatex...)
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_seconds, cpu_seconds))
        resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
    return apply


def run_robodyn(*args: str, cwd: str | Path | None = None, cpu_seconds: int = CPU_SECONDS,
                memory_bytes: int = MEMORY_BYTES, wall_seconds: int = WALL_SECONDS,
                stdin: str | None = None) -> subprocess.CompletedProcess:
    """Run ``robodyn ARGS...`` in a bounded child process and return it when it ends."""
    command = [sys.executable, "-c", "from robodyn.cli.main import main; main()", *args]
    process = subprocess.Popen(command, cwd=cwd, text=True, stdin=subprocess.PIPE,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               preexec_fn=_limits(cpu_seconds, memory_bytes),
                               env={**os.environ, "COLUMNS": "120"})
    try:
        stdout, stderr = process.communicate(stdin, timeout=wall_seconds)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        pytest.fail(f"robodyn {' '.join(args)} ran for more than {wall_seconds} s")
    return subprocess.CompletedProcess(command, process.returncode, stdout, stderr)
