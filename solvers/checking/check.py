"""Grading one answer and one student: never raises for anything the student wrote.

:func:`check_item` resolves the item path, parses the answer with robodyn's parser (never
``eval``) and judges it (:mod:`~robodyn.solvers.checking.judge`,
:mod:`~robodyn.solvers.checking.numeric`) under ``Settings.answer_seconds``; an unknown
exercise or item, an unreadable, empty or over-budget answer (or a numeric one that is
not finite) is ``invalid``, and
any other failure while grading becomes that item's ``invalid`` verdict, never the batch's.
Once every answer of a student is graded, each wrong one is checked against the key
recomputed from the student's own earlier answers (:mod:`.follow_through`) and told where
their work first departs.
A command's own time limit (``--timeout``) passes through. :func:`check_student` grades
every answer of one student; once the file's grading has used ``Settings.file_seconds``
(counted from ``started``), its remaining answers are ``invalid`` without being graded, so
one file cannot hold up the class (an answer already started keeps its own budget).
"""

from __future__ import annotations

from dataclasses import replace
from time import monotonic   # the file budget's clock (batch reads it here too)
from typing import Any, Mapping

from robodyn.solvers.checking import diagnosis as fb
from robodyn.solvers.checking.answers import AnswerItem, FileError, StudentAnswers, failure_reason
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.follow_through import (
    StudentWork, departure, follow_through, numeric_follow_through,
)
from robodyn.solvers.checking.judge import judge, sampler_for
from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.checking.numeric import judge_numeric
from robodyn.solvers.checking.results import ItemResult, Settings, StudentResult
from robodyn.solvers.checking.targets import Target, known_items, resolve
from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.parser import parse_expression
from robodyn.solvers.time_limit import TimeLimitExceeded, is_running, time_limit

__all__ = ["check_item", "check_student"]


def check_item(key: AnswerKey | None, answer: AnswerItem, settings: Settings = Settings()) -> ItemResult:
    """Grade one answer against its key; never raises for anything the student wrote."""
    return _check_item(key, answer, settings)[0]


def _check_item(key: AnswerKey | None, answer: AnswerItem, settings: Settings) -> tuple[ItemResult, Any]:
    """The item's result and the parsed answer (None when it was not read)."""
    read: list = [None]

    def result(verdict: str, fraction: float, diagnoses=(), notes=(), parsed=None, points=1.0):
        read[0] = parsed
        kept = parsed if settings.latex_answers else None
        return ItemResult(answer.exercise, answer.item, answer.answer, verdict,
                          round(points * fraction, 6), points, tuple(diagnoses), tuple(notes),
                          kept, answer.line, key.q if key else ())
    return _judged(key, answer, settings, result), read[0]


def _judged(key: AnswerKey | None, answer: AnswerItem, settings: Settings, result) -> ItemResult:
    if key is None:
        return result("invalid", 0, [Diagnosis("unknown_exercise", data={"exercise": answer.exercise})],
                      points=0.0)
    target = resolve(key, answer.item)
    if target is None:
        known = known_items(key)
        return result("invalid", 0, [Diagnosis("unknown_item", data={
            "exercise": key.id, "item": answer.item, "known": ", ".join(known[:12])
            + (", ..." if len(known) > 12 else "")})], points=0.0)
    points = key.item_points(answer.item)
    if answer.problem:
        data = {"message": answer.problem, "lines": ", ".join(map(str, answer.lines))}
        return result("invalid", 0, [Diagnosis(answer.problem_kind, data=data)], points=points)
    if not answer.answer.strip():
        return result("invalid", 0, [Diagnosis("empty")], points=points)
    try:
        return _graded(key, target, answer, settings, result, points)
    except Exception as error:  # noqa: BLE001 - one answer's failure is that item's, never the batch's
        return result("invalid", 0, [Diagnosis("failed", data={"message": failure_reason(error)})], points=points)


def _graded(key: AnswerKey, target: Target, answer: AnswerItem, settings: Settings, result, points: float):
    """Parse and judge under the answer's time limit (a limit of the command passes through)."""
    try:
        with time_limit(settings.answer_seconds) as limit:
            try:
                if target.numeric:  # shown as written, unit included
                    verdict, fraction, diagnoses, notes = judge_numeric(key, target, answer.answer, settings)
                    parsed = None
                else:
                    parsed = parse_expression(answer.answer, key.symbols)
                    verdict, fraction, diagnoses, notes = judge(key, target, parsed, settings)
            except ExpressionError as error:
                return result("invalid", 0, [fb.parse_diagnosis(error)], points=points)
    except TimeLimitExceeded as error:  # a timer that fired while a nested limit was being closed
        if is_running(error):
            raise
        limit.expired = True
    if limit.expired:
        return result("invalid", 0, [Diagnosis("timeout", data={"seconds": settings.answer_seconds})],
                      points=points)
    return result(verdict, fraction, diagnoses, notes, parsed, points)


def check_student(student: StudentAnswers, keys: Mapping[str, AnswerKey],
                  settings: Settings = Settings(),
                  started: float | None = None) -> tuple[StudentResult, list[FileError]]:
    """Grade every answer of a student; unknown exercises and items are also file errors.

    ``started`` (:func:`time.monotonic`, default now) is when grading the file began."""
    deadline = (monotonic() if started is None else started) + settings.file_seconds
    graded: list[tuple[ItemResult, Any]] = []
    errors = []
    for answer in student.items:
        if monotonic() >= deadline:
            graded.append((_over_file_budget(keys.get(answer.exercise), answer, settings), None))
            continue
        result, parsed = _check_item(keys.get(answer.exercise), answer, settings)
        graded.append((result, parsed))
        if result.diagnoses and result.diagnoses[0].kind in ("unknown_exercise", "unknown_item"):
            what = (f"unknown exercise {answer.exercise!r}" if result.diagnoses[0].kind == "unknown_exercise"
                    else f"exercise {answer.exercise} has no result {answer.item!r}")
            errors.append(FileError(student.source, answer.line, what))
    items = _carried_forward(graded, keys, settings, deadline)
    return StudentResult(student.id, student.name, student.source, tuple(items), student.email), errors


def _carried_forward(graded: list[tuple[ItemResult, Any]], keys: Mapping[str, AnswerKey],
                     settings: Settings, deadline: float) -> list[ItemResult]:
    """Each wrong answer checked against the key recomputed from the student's own earlier
    answers (follow-through), and every answer that is not right told where the student's
    work first departs from the key."""
    works: dict[str, StudentWork] = {}
    for result, parsed in graded:
        key = keys.get(result.exercise)
        if key is None or resolve(key, result.item) is None:
            continue
        work = works.setdefault(result.exercise, StudentWork(key))
        work.lines[result.item] = result.line or 0
        if result.verdict == "invalid":
            work.unusable[result.item] = result.answer
            continue
        if parsed is not None:
            work.parsed[result.item] = parsed
        if result.verdict != "correct":
            work.wrong[result.item] = result.answer
    items = []
    for result, parsed in graded:
        work = works.get(result.exercise)
        target = resolve(work.key, result.item) if work is not None else None
        if target is None or result.verdict == "correct":
            items.append(result)
            continue
        if result.verdict in ("incorrect", "partial") and monotonic() < deadline \
                and (parsed is not None or target.numeric):
            result = _followed_through(work, target, result, parsed, settings)
        items.append(replace(result, departs=departure(work, target)))
    return items


def _followed_through(work: StudentWork, target: Target, result: ItemResult, parsed: Any,
                      settings: Settings) -> ItemResult:
    """The result, or its follow-through verdict when the answer is consistent with the
    student's earlier answers and that earns more than the result's own partial credit."""
    key = work.key
    score = round(result.max_score * key.follow_through, 6)
    if score <= result.score:
        return result
    found = None
    try:
        with time_limit(settings.diagnosis_seconds):
            found = (numeric_follow_through(work, target, result.answer, settings) if target.numeric
                     else follow_through(work, target, parsed, sampler_for(key, settings)))
    except TimeLimitExceeded as error:
        if is_running(error):
            raise
    except Exception:  # noqa: BLE001 - follow-through is a bonus: its failure leaves the verdict
        found = None
    if found is None:
        return result
    return replace(result, verdict="follow_through", score=score, consistent_with=found.consistent_with)


def _over_file_budget(key: AnswerKey | None, answer: AnswerItem, settings: Settings) -> ItemResult:
    """An answer left ungraded because its file used up ``Settings.file_seconds``."""
    points = 0.0
    if key is not None and resolve(key, answer.item) is not None:
        points = key.item_points(answer.item)
    return ItemResult(answer.exercise, answer.item, answer.answer, "invalid", 0.0, points,
                      (Diagnosis("file_timeout", data={"seconds": settings.file_seconds}),),
                      line=answer.line, joints=key.q if key else ())
