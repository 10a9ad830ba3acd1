"""Time limits for a block of work: a timer that interrupts it, nesting, no thread needed.

In: a number of seconds. Out: a context manager whose block is interrupted when its time is
up (``limit.expired`` then says so); inner limits never outlive outer ones. Used per answer
by the checker and per command by ``--timeout`` (:func:`command_time_limit`, which names
the :func:`stage` that was running). Outside the main thread there is no timer and the
block runs unbounded.

>>> with command_time_limit(5):
...     with stage("solving e1"):
...         current_stage()
'solving e1'
"""

from __future__ import annotations

import signal
import threading
import time
from contextlib import contextmanager
from typing import Iterator

from robodyn.solvers.errors import TimeLimitError

__all__ = ["time_limit", "TimeLimitExceeded", "command_time_limit", "stage", "current_stage",
           "is_running", "forget_inherited_limits"]


class TimeLimitExceeded(BaseException):
    """Raised inside a :func:`time_limit` block when its time is up.

    A BaseException, like KeyboardInterrupt: code that isolates failures with
    ``except Exception`` (one student's file, one answer) must not swallow a time limit."""

    def __init__(self, owner: object):
        super().__init__("time limit exceeded")
        self.owner = owner


class _Limit:
    def __init__(self, seconds: float):
        self.seconds = seconds
        self.deadline = 0.0
        self.expired = False


_active: list[_Limit] = []


def _on_alarm(signum, frame):  # noqa: ARG001 - signal handler signature
    now = time.monotonic()
    # the outermost limit that is due owns the exception, so inner handlers let it through
    for limit in _active:
        if limit.deadline <= now + 1e-3:
            raise TimeLimitExceeded(limit)
    _arm()


def _arm() -> None:
    if _active:
        remaining = min(limit.deadline for limit in _active) - time.monotonic()
        signal.setitimer(signal.ITIMER_REAL, max(remaining, 1e-4))
    else:
        signal.setitimer(signal.ITIMER_REAL, 0)


def _timers_usable() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


@contextmanager
def time_limit(seconds: float) -> Iterator[_Limit]:
    """Run a block for at most ``seconds``; afterwards ``limit.expired`` says if it was cut.

    Limits nest (an inner one never outlives an outer one). Outside the main thread there is
    no timer and the block runs unbounded.
    """
    limit = _Limit(seconds)
    if not _timers_usable():
        yield limit
        return
    limit.deadline = time.monotonic() + seconds
    previous = signal.signal(signal.SIGALRM, _on_alarm) if not _active else None
    _active.append(limit)
    _arm()
    try:
        yield limit
    except TimeLimitExceeded as error:
        if error.owner is not limit:
            raise
        limit.expired = True
    finally:
        _active.remove(limit)
        _arm()
        if previous is not None:
            signal.signal(signal.SIGALRM, previous)


def is_running(error: TimeLimitExceeded) -> bool:
    """True when ``error`` belongs to a limit still running (an outer one, e.g. the command's),
    so a handler of an inner block must let it through."""
    return any(error.owner is limit for limit in _active)


def forget_inherited_limits() -> None:
    """In a forked worker: drop the limits and stages copied from the parent. The parent
    enforces its own limit; a copy here would fire in the worker as a foreign exception.
    (Interval timers are not inherited across fork, so only the bookkeeping is.)"""
    _active.clear()
    _stages.clear()
    _interrupted.clear()
    _command_limits.clear()


# --------------------------------------------------------------------------- a command's limit

_stages: list[str] = []
_interrupted: list[str] = []   # the innermost stage the command's limit cut, while it unwinds
_command_limits: list[_Limit] = []


@contextmanager
def stage(description: str) -> Iterator[None]:
    """Name the work of a block (``"solving u05-e10"``) for a time-limit message."""
    _stages.append(description)
    try:
        yield
    except TimeLimitExceeded as error:
        # only the command's own limit names a stage: an inner one (one answer's) is caught
        # inside and must not leave its stage behind for a later message
        if not _interrupted and any(error.owner is limit for limit in _command_limits):
            _interrupted.append(description)
        raise
    finally:
        _stages.pop()


def current_stage() -> str:
    """The innermost stage running now, or ``"starting"``."""
    return _stages[-1] if _stages else "starting"


@contextmanager
def command_time_limit(seconds: float | None) -> Iterator[None]:
    """Bound a whole command: past ``seconds`` (none if 0 or None) raise
    :class:`TimeLimitError` naming the stage that was running."""
    if not seconds or seconds <= 0 or seconds != seconds or seconds == float("inf"):
        yield   # no limit (0, None, or a bound no timer can hold)
        return
    _interrupted.clear()
    with time_limit(seconds) as limit:
        _command_limits.append(limit)
        try:
            yield
        finally:
            _command_limits.remove(limit)
    if limit.expired:
        running = _interrupted[0] if _interrupted else current_stage()
        _interrupted.clear()
        raise TimeLimitError(seconds, running)
