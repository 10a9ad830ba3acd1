"""What checking produces, as plain data: per item, per student, per batch; and its settings.

:class:`ItemResult` (a verdict -- ``correct``, ``follow_through``, ``partial``, ``incorrect``,
``invalid`` --, a
score and :class:`~robodyn.solvers.checking.diagnosis.Diagnosis` records),
:class:`StudentResult` (a student's items, summed), :class:`CheckReport` (every student and
every file error of a batch) and :class:`Settings` (the budgets and tolerances of one answer,
and the budget of one answer file).

>>> item = ItemResult("e1", "tau.1", "m*g", "partial", 0.5, 1.0)
>>> StudentResult("A1", "Ana", "ana.yaml", (item, item)).score
1.0
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from robodyn.solvers.checking.answers import FileError
from robodyn.solvers.checking.diagnosis import Diagnosis

__all__ = ["Settings", "ItemResult", "StudentResult", "CheckReport"]


@dataclass(frozen=True)
class Settings:
    """Budgets of one answer (seconds) and tolerances."""

    answer_seconds: float = 2.0        # parse + judge; beyond it the answer is invalid
    diagnosis_seconds: float = 1.0     # naming the mistake; beyond it the verdict stands alone
    confirm_seconds: float = 0.3       # symbolic confirmation of a numeric agreement
    credit_seconds: float = 0.5        # term credit of a wrong answer; beyond it what is not yet
                                       # measured (an expression, a matrix's entries) earns none
    file_seconds: float = 60.0         # one answer file (or one student of a class CSV); beyond
                                       # it the file's remaining answers are invalid
    relative_tolerance: float = 1e-8
    numeric_tolerance: float = 1e-3    # relative, for answers of numeric.<path> (they are rounded);
                                       # an exercise's ``tolerance`` overrides it
    points: int = 6
    latex_answers: bool = False        # keep each parsed answer (feedback documents show it in LaTeX)


@dataclass(frozen=True)
class ItemResult:
    """One graded item; ``diagnoses`` say what is wrong, ``notes`` remark on a right answer."""

    exercise: str
    item: str
    answer: str
    verdict: str
    score: float
    max_score: float
    diagnoses: tuple[Diagnosis, ...] = ()
    notes: tuple[Diagnosis, ...] = ()
    parsed: Any = None                 # the parsed answer (sympy), kept for feedback documents
    line: int | None = None
    joints: tuple = ()
    # follow-through: the student's own earlier answers (item path, answer as written) that a
    # ``follow_through`` answer is consistent with
    consistent_with: tuple[tuple[str, str], ...] = ()
    # where the student's work first departs from the key: a result path (``center_of_mass.3``,
    # ``M``), one of this item's dependencies or the item itself; None for a right answer
    departs: str | None = None


@dataclass(frozen=True)
class StudentResult:
    id: str
    name: str
    source: str
    items: tuple[ItemResult, ...]
    email: str = ""          # from the answer file, when it gives one

    @property
    def score(self) -> float:
        return round(sum(item.score for item in self.items), 6)

    @property
    def max_score(self) -> float:
        return round(sum(item.max_score for item in self.items), 6)


@dataclass(frozen=True)
class CheckReport:
    students: tuple[StudentResult, ...]
    errors: tuple[FileError, ...]
