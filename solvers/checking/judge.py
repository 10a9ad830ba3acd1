"""One parsed answer against its key value: verdict, fraction right, diagnoses, notes.

A scalar is compared at the sampler's points; a vector or matrix entry by entry (a row
vector counts for a column one). A wrong answer's credit is :mod:`.credit`'s: the entries
that carry work, each by its terms, as the exercise's ``partial`` says. A numeric
agreement is confirmed symbolically (the exact trig zero test of
:mod:`robodyn.solvers.expressions.trig`, then ``simplify`` on a small budget); a difference
that is numerically nil but symbolically not is a rounded constant, accepted with a note.
A Coriolis matrix other than Christoffel's is right when C q̇ is and Ṁ − 2C stays skew.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import sympy as sp

from robodyn.solvers.checking import credit
from robodyn.solvers.checking import diagnosis as fb
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.checking.results import Settings
from robodyn.solvers.checking.sampler import Sampler
from robodyn.solvers.checking.targets import Target
from robodyn.solvers.expressions.trig import vanishes
from robodyn.solvers.time_limit import time_limit

__all__ = ["judge", "as_shape", "confirm_all", "other_coriolis", "sampler_for"]


_samplers: dict[int, tuple[AnswerKey, Sampler]] = {}


def sampler_for(key: AnswerKey, settings: Settings) -> Sampler:
    """One sampler per key object (its key values cached across the answers it checks)."""
    found = _samplers.get(id(key))
    if found is None or found[0] is not key or found[1].count != settings.points \
            or found[1].tolerance != settings.relative_tolerance:
        found = _samplers[id(key)] = (key, Sampler(key, settings.points, settings.relative_tolerance))
    return found[1]


def judge(key: AnswerKey, target: Target, parsed: sp.Basic, settings: Settings):
    """(verdict, fraction right, diagnoses, notes) of a parsed symbolic answer."""
    sampler = sampler_for(key, settings)
    expected = target.value
    if isinstance(expected, sp.MatrixBase):
        answer = as_shape(parsed, expected.shape)
        if answer is None:
            return "incorrect", 0.0, [fb.shape_diagnosis(parsed, expected)], []
        right = [sampler.same(a, k) for a, k in zip(answer, expected)]
        notes: list[Diagnosis] = []
        if all(right):
            notes = confirm_all(answer, expected, sampler, settings)
            return "correct", 1.0, [], notes
        if target.path == "C" and key.Mdot is not None:
            verdict = other_coriolis(key, answer, expected, sampler, right)
            if verdict is not None:
                return verdict
        fraction = credit.matrix_fraction(answer, expected, right, key.partial, settings.credit_seconds)
        verdict = credit.verdict_of(fraction)
        with time_limit(settings.diagnosis_seconds) as limit:
            diagnoses = fb.diagnose_matrix(answer, expected, right, sampler, key,
                                           key.variants.get(target.base, ()), target.base)
        if limit.expired:
            diagnoses = fb.entries_only(expected, right, target.base)
        return verdict, fraction, diagnoses, []
    if isinstance(parsed, sp.MatrixBase):
        if parsed.shape != (1, 1):
            return "incorrect", 0.0, [fb.shape_diagnosis(parsed, expected)], []
        parsed = parsed[0, 0]
    if sampler.same(parsed, expected):
        return "correct", 1.0, [], confirm_all([parsed], [expected], sampler, settings)
    with time_limit(settings.diagnosis_seconds) as limit:
        diagnoses = fb.diagnose(parsed, expected, sampler, key)
    if limit.expired:
        diagnoses = [Diagnosis("no_detail")]
    fraction = credit.scalar_fraction(parsed, expected, key.partial, settings.credit_seconds)
    return credit.verdict_of(fraction), fraction, diagnoses, []


def as_shape(parsed: sp.Basic, shape: tuple[int, int]) -> sp.MatrixBase | None:
    """The answer as a matrix of ``shape``; a row vector counts for a column one."""
    if not isinstance(parsed, sp.MatrixBase):
        return None
    if parsed.shape == shape:
        return parsed
    if 1 in shape and parsed.shape == shape[::-1]:
        return parsed.T
    return None


def confirm_all(answers: Sequence, expected: Sequence, sampler: Sampler, settings: Settings) -> list[Diagnosis]:
    """Confirm a numeric agreement symbolically (expand, then simplify, on a small budget).

    A difference that neither removes and that is numerically above rounding noise is a
    rounded constant (``0.333333333`` for 1/3): accepted, with a note. Pairs the budget left
    unchecked are unconfirmed too (the same note, never a silent symbolic confirmation).
    """
    pairs = list(zip(answers, expected))
    unconfirmed = []
    checked = 0
    with time_limit(settings.confirm_seconds) as limit:
        for a, k in pairs:
            difference = sp.expand(a - k)
            # the exact trig zero test first (angle sums, sin² + cos² = 1), simplify last
            if difference != 0 and not vanishes(difference) and sp.simplify(difference) != 0:
                unconfirmed.append((a, k))
            checked += 1
    if limit.expired:
        unconfirmed += pairs[checked:]
    for a, k in unconfirmed:
        value, _ = sampler.evaluate(a)
        wanted, magnitude = sampler.evaluate(k, cache=True)
        with np.errstate(all="ignore"):
            if np.nanmax(np.abs(value - wanted) / np.maximum(magnitude, 1e-300)) > 1e-12:
                return [Diagnosis("within_tolerance")]
    return []


def other_coriolis(key: AnswerKey, answer: sp.MatrixBase, expected: sp.MatrixBase, sampler: Sampler,
                   right: Sequence[bool] | None = None):
    """A C that is not Christoffel's but gives the same C q̇: right if Ṁ − 2C stays skew.

    Otherwise its credit is the fraction of Christoffel's considered entries it has right
    (each entry all or nothing; nothing under ``partial: none``)."""
    qd = sp.ImmutableMatrix(key.qd)
    if not all(sampler.same(a, k) for a, k in zip(answer * qd, expected * qd)):
        return None
    N = key.Mdot - 2 * answer
    skew = all(sampler.same(N[i, j], -N[j, i]) for i in range(N.rows) for j in range(i, N.cols))
    if skew:
        return "correct", 1.0, [], [Diagnosis("not_christoffel")]
    if right is None:
        right = [sampler.same(a, k) for a, k in zip(answer, expected)]
    fraction = 0.0 if key.partial == "none" else credit.entry_fraction(expected, right)
    return credit.verdict_of(fraction), fraction, [Diagnosis("not_skew")], []
