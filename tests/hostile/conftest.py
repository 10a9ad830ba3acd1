"""The hostile corpus runs robodyn as a user would: a separate process, bounded in CPU time,
memory and wall time, so that a case that hangs or balloons fails its test instead of CI.

Use the ``robodyn`` fixture: ``result = robodyn("validate", str(path))`` returns the
finished process (``returncode``, ``stdout``, ``stderr``; text). A process that outlives its
wall-time bound is killed (with its whole process group) and the test fails saying so.
"""

from __future__ import annotations

import subprocess

import pytest

from support.processes import run_robodyn


@pytest.fixture
def robodyn():
    return run_robodyn


def assert_clean_error(result: subprocess.CompletedProcess, *, code: int = 2, says: str = "") -> None:
    """One located message, the exit code, and never a Python traceback."""
    assert "Traceback" not in result.stderr, result.stderr[-2000:]
    assert result.returncode == code, (result.returncode, result.stderr[-2000:])
    assert says in result.stderr, result.stderr[-2000:]
