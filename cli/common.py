"""What every command shares: the human language of the prose, turning a RobodynError
into one message and exit code 2, and the shell completion of exercise paths.

Nothing here imports sympy: ``robodyn --help`` and shell completion (which runs the
command once per Tab) stay as fast as Typer itself."""

from __future__ import annotations

import functools
import os
import sys
from enum import Enum
from typing import Annotated, Any, Callable, TypeVar

import typer

from robodyn.solvers.errors import RobodynError

__all__ = ["exit_on_error", "USAGE_ERROR", "Language", "Timeout", "DEFAULT_TIMEOUT", "MAX_TIMEOUT", "NoCache",
           "complete_exercise_path", "EXERCISE_SUFFIXES"]

USAGE_ERROR = 2
F = TypeVar("F", bound=Callable[..., Any])


# Seconds a whole command (solve, render, check) may take by default; 0 is no limit.
DEFAULT_TIMEOUT = 600.0


MAX_TIMEOUT = 7 * 24 * 3600.0   # a week: beyond it a timer is no bound anyone means


def _checked_timeout(seconds: float) -> float:
    if not (0 <= seconds <= MAX_TIMEOUT):   # also refuses nan, which compares false
        raise typer.BadParameter(f"must be 0 (no limit) or a number of seconds up to "
                                 f"{MAX_TIMEOUT:g}, not {seconds:g}")
    return seconds


Timeout = Annotated[float, typer.Option(
    "--timeout", callback=_checked_timeout,
    help="Seconds the whole command may take (0: no limit); past it, one message names the "
         "stage that was running and the exit code is 3.")]


NoCache = Annotated[bool, typer.Option(
    "--no-cache",
    help="Neither read nor write the cache of solved exercises (see docs/cli.md, Cache).")]


class Language(str, Enum):
    """The human language of a document's prose and of the feedback (``--lang``)."""

    es = "es"
    en = "en"


def exit_on_error(func: F) -> F:
    """Run a command; a RobodynError becomes ``error: <message>`` on stderr and its exit code
    (2 for bad input, 3 for a time limit)."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except RobodynError as error:
            print(f"error: {error}", file=sys.stderr)
            raise typer.Exit(error.exit_code) from None

    return wrapper  # type: ignore[return-value]


EXERCISE_SUFFIXES = (".yaml", ".yml")


def complete_exercise_path(incomplete: str) -> list[str]:
    """Shell completion of an exercise path: the folders and ``*.yaml``/``*.yml`` files
    whose path starts with ``incomplete`` (folders end in ``/``; hidden entries only when
    ``incomplete`` names a dot), sorted. Typer calls it on Tab (``--install-completion``).

    >>> complete_exercise_path("/nonexistent-folder/")
    []
    """
    folder, prefix = os.path.split(incomplete)
    try:
        entries = list(os.scandir(folder or "."))
    except OSError:   # no such folder, not readable
        return []
    found = []
    for entry in entries:
        if not entry.name.startswith(prefix) or (entry.name.startswith(".") and not prefix.startswith(".")):
            continue
        path = os.path.join(folder, entry.name)
        try:
            if entry.is_dir():
                found.append(path + os.sep)
            elif entry.name.lower().endswith(EXERCISE_SUFFIXES):
                found.append(path)
        except OSError:   # a broken link
            continue
    return sorted(found)
