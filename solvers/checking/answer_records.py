"""What an answer file holds, as records: each answer as written, with its line.

:class:`AnswerItem` (one answer; ``problem`` set when it cannot be used at all),
:class:`StudentAnswers` (one student's answers) and :class:`FileError` (a file, a line or
an answer that could not be used: reported, while the rest is graded).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from robodyn.solvers.errors import ExerciseError

__all__ = ["AnswerItem", "StudentAnswers", "FileError", "CONTROL", "control_message",
           "error_message", "is_answer_data"]

CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f]")


@dataclass(frozen=True)
class AnswerItem:
    """One answer as written. ``problem`` is set when the answer cannot be graded at all;
    ``problem_kind`` names it for the feedback (``unreadable``; ``duplicate``, answered on
    ``lines``; ``yaml_syntax``, a line that is not YAML)."""

    exercise: str
    item: str
    answer: str
    line: int | None = None
    problem: str | None = None
    problem_kind: str = "unreadable"
    lines: tuple[int, ...] = ()


@dataclass(frozen=True)
class StudentAnswers:
    id: str
    name: str
    source: str
    items: tuple[AnswerItem, ...]
    email: str = ""          # optional; the LMS gradebooks identify students by it


@dataclass(frozen=True)
class FileError:
    """A file, a line or an answer that could not be used; the rest of the batch goes on."""

    file: str
    line: int | None
    message: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}: {self.message}" if self.line else f"{self.file}: {self.message}"


def is_answer_data(data: object) -> bool:
    """An answer file's top level is a mapping with ``student`` (exercise files have ``kind``)."""
    return isinstance(data, dict) and "student" in data


def control_message(match: re.Match) -> str:
    return (f"control character U+{ord(match.group()):04X} (an answer file holds text: "
            "only tabs and line breaks besides printable characters)")


def error_message(error: ExerciseError) -> str:
    text = f"{error.key}: {error.message}" if error.key else error.message
    return text + (f" (hint: {error.hint})" if error.hint else "")
