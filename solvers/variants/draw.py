"""A student's numbers: drawn from a hash of the seed, the exercise id and the student id.

In: a :class:`~.spec.VariantSpec`, the seed text, the exercise id, the student id. Out:
``{parameter: Choice}``. Each parameter's index comes from SHA-256 of
``seed, exercise id, student id, try number, parameter name`` (never Python's ``hash()``,
which changes between runs), so the same seed and id always give the same numbers, whatever
the roster's order or size. With constraints, tries 0, 1, 2... are drawn until one meets
them all (deterministic rejection sampling, at most :data:`MAX_TRIES`); a student for whom
none does is an ExerciseError that says so.

>>> from robodyn.solvers.variants.quantities import read_choice
>>> from robodyn.solvers.variants.spec import Parameter, VariantSpec
>>> spec = VariantSpec((Parameter("R", tuple(read_choice(f"{v} mm") for v in (80, 90, 100))),))
>>> draw_values(spec, "2026", "e1", "A01") == draw_values(spec, "2026", "e1", "A01")
True
"""

from __future__ import annotations

import hashlib
from typing import Mapping

import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.variants.quantities import Choice
from robodyn.solvers.variants.spec import VariantSpec

__all__ = ["draw_values", "uniform_index", "MAX_TRIES"]

MAX_TRIES = 1000


def uniform_index(count: int, *parts: str) -> int:
    """An index in ``range(count)`` from SHA-256 of ``parts`` (joined unambiguously)."""
    digest = hashlib.sha256("\x1f".join(parts).encode("utf-8")).digest()
    return int.from_bytes(digest, "big") % count   # 256 bits: the bias is below 2^-240


def draw_values(spec: VariantSpec, seed: str, exercise_id: str, student_id: str,
                symbols: Mapping[str, sp.Symbol] | None = None,
                base: Mapping[sp.Symbol, sp.Expr] | None = None) -> dict[str, Choice]:
    """``{parameter: Choice}`` for one student. ``symbols`` (the exercise's) and ``base``
    (its own values in SI) are what the constraints are evaluated with."""
    symbols = symbols or {}
    for attempt in range(MAX_TRIES):
        drawn = {p.name: p.choices[uniform_index(len(p.choices), seed, exercise_id, student_id,
                                                 str(attempt), p.name)]
                 for p in spec.parameters}
        if not spec.constraints:
            return drawn
        subs = dict(base or {})
        subs.update({symbols.get(name, sp.Symbol(name)): choice.si for name, choice in drawn.items()})
        if all(constraint.holds(subs) for constraint in spec.constraints):
            return drawn
    raise ExerciseError("constraints", f"no values meeting the constraints of {exercise_id} "
                                       f"({'; '.join(c.text for c in spec.constraints)}) were drawn "
                                       f"in {MAX_TRIES} tries for student {student_id}",
                        hint="widen the ranges or relax the constraints")
