"""What every command shares: turning a RobodynError into one message and exit code 2."""

from __future__ import annotations

import functools
import sys
from typing import Any, Callable, TypeVar

import typer

from robodyn.solvers.errors import RobodynError

__all__ = ["exit_on_error", "USAGE_ERROR"]

USAGE_ERROR = 2
F = TypeVar("F", bound=Callable[..., Any])


def exit_on_error(func: F) -> F:
    """Run a command; a RobodynError becomes ``error: <message>`` on stderr and exit 2."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except RobodynError as error:
            print(f"error: {error}", file=sys.stderr)
            raise typer.Exit(USAGE_ERROR) from None

    return wrapper  # type: ignore[return-value]
