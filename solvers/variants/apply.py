"""An exercise with one student's numbers: the same exercise, those numbers merged into its
``values`` (a drawn value replaces the file's own value of that parameter).

In: an :class:`~robodyn.solvers.exercise.model.Exercise` with a ``variants`` spec and the
student's ``{parameter: Choice}``. Out: the exercise for that student, whose
``variants.drawn`` holds the numbers (the statements' placeholders and data line show them).
A body's values are quantities (number, unit, SI); a robot's are SI numbers. The symbolic
part of the exercise is untouched, so its symbolic solution is the same for every student.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Mapping

from robodyn.solvers.exercise import model as m
from robodyn.solvers.variants.quantities import Choice

__all__ = ["apply_variant", "drawn_texts"]


def apply_variant(exercise: m.Exercise, drawn: Mapping[str, Choice]) -> m.Exercise:
    """The exercise with ``drawn`` as (part of) its values."""
    spec = exercise.variants
    if spec is None:
        raise ValueError(f"exercise {exercise.id} has no variants")
    problem = exercise.problem
    values = dict(problem.values)
    for name in spec.names:
        choice = drawn[name]
        symbol = exercise.symbols[name]
        if isinstance(problem, m.BodyProblem):
            values[symbol] = m.Quantity(value=choice.value, unit=choice.unit, si=choice.si)
        else:
            values[symbol] = choice.si
    order = tuple((name, drawn[name]) for name in spec.names)
    return replace(exercise, problem=replace(problem, values=values),
                   variants=replace(spec, drawn=order))


def drawn_texts(drawn: Mapping[str, Choice]) -> dict[str, str]:
    """``{parameter: "95 mm"}`` as variants.json writes them."""
    return {name: choice.text for name, choice in drawn.items()}
