"""One exception tree for everything a user can get wrong.

The CLI turns a :class:`RobodynError` into one message on stderr and its ``exit_code``
(2: a bad input file or unusable arguments; 3: a command's time limit); nothing below it
ever reaches the user as a traceback.
"""

from __future__ import annotations

__all__ = ["RobodynError", "ExerciseError", "ExpressionError", "OutputError", "TimeLimitError"]


class RobodynError(Exception):
    """Root of robodyn's domain errors."""

    exit_code = 2


class ExerciseError(RobodynError):
    """A problem in an input file, located by file, line and key.

    >>> str(ExerciseError("body.mass", "not a number", file="e.yaml", line=4, hint="write e.g. 2.5"))
    'e.yaml:4: body.mass: not a number (hint: write e.g. 2.5)'
    """

    def __init__(self, key: str | None, message: str, *, file: str | None = None,
                 line: int | None = None, hint: str | None = None):
        self.key = key
        self.message = message
        self.file = file
        self.line = line
        self.hint = hint
        super().__init__(str(self))

    def located(self, *, file: str | None = None, line: int | None = None) -> "ExerciseError":
        """Return a copy that fills in a file and line where they are still unknown."""
        return ExerciseError(self.key, self.message, file=self.file or file,
                             line=self.line if self.line is not None else line, hint=self.hint)

    def __str__(self) -> str:
        where = self.file or "<input>"
        if self.line is not None:
            where += f":{self.line}"
        text = f"{where}: "
        if self.key:
            text += f"{self.key}: "
        text += self.message
        if self.hint:
            text += f" (hint: {self.hint})"
        return text


class ExpressionError(RobodynError):
    """A formula that cannot be read; ``position`` is the 0-based character offset."""

    def __init__(self, message: str, text: str = "", position: int | None = None):
        self.message = message
        self.text = text
        self.position = position
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.position is None:
            return self.message
        return f"{self.message} at position {self.position + 1}"


class OutputError(RobodynError):
    """An output cannot be produced (missing TeX engine, refusing to overwrite an input...)."""


class TimeLimitError(RobodynError):
    """A command ran past its ``--timeout``; the message names the stage that was running.

    >>> str(TimeLimitError(30, "solving u05-e11 (Euler-Lagrange)"))
    'time limit of 30 s reached while solving u05-e11 (Euler-Lagrange) (hint: give --timeout a larger number of seconds, or 0 for none)'
    """

    exit_code = 3

    def __init__(self, seconds: float, stage: str):
        self.seconds = seconds
        self.stage = stage
        super().__init__(f"time limit of {seconds:g} s reached while {stage} "
                         "(hint: give --timeout a larger number of seconds, or 0 for none)")
