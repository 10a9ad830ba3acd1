"""What every command shares: the human language of the prose, and turning a RobodynError
into one message and exit code 2."""

from __future__ import annotations

import functools
import sys
from enum import Enum
from typing import Any, Callable, TypeVar

import typer

from robodyn.solvers.errors import RobodynError

__all__ = ["exit_on_error", "USAGE_ERROR", "Language"]

USAGE_ERROR = 2
F = TypeVar("F", bound=Callable[..., Any])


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
