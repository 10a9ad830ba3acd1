"""Figures by label: an exercise's ``figure: {label: robot, caption: {es: ..., en: ...}}`` and
the ``{fig:label}`` references in statements.

``figure_name`` and ``figure_references`` read one file (located errors); ``check_figure_labels``
checks a set: labels unique, every reference names a figure of the set. Any other ``{...}`` in a
statement (a per-student value such as ``{R}``) is left alone.
"""

from __future__ import annotations

import re
from typing import Callable, Iterable

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader, dotted

__all__ = ["LABEL", "REFERENCE", "figure_name", "figure_references", "check_figure_labels", "has_figure"]

LABEL = re.compile(r"[A-Za-z0-9_-]+")
REFERENCE = re.compile(r"\{fig:([^{}]*)\}")


def figure_name(r: FieldReader, kind: str, read_text: Callable) -> m.FigureName:
    """The ``figure`` key of an exercise file (only body and robot exercises have a figure)."""
    path = ("figure",)
    if kind == "concept":
        raise r.error(path, "a concept exercise has no figure",
                      hint="remove 'figure:'; only body and robot exercises are drawn")
    r.mapping(path, ("label", "caption"), required=("label",))
    label = r.string(path + ("label",))
    if not LABEL.fullmatch(label):
        raise r.error(path + ("label",), f"{label!r} is not a figure label",
                      hint="a label is letters, digits, '-' and '_', e.g. 'robot' or 'prism-1'")
    caption = read_text(r, path + ("caption",)) if r.has(path + ("caption",)) else None
    return m.FigureName(label=label, caption=caption, line=r.line(path + ("label",)))


def figure_references(r: FieldReader) -> tuple[m.FigureReference, ...]:
    """Every ``{fig:label}`` of the statement, in order, with its key and line; a malformed
    label is an error here (an unknown one only when the set is known)."""
    statement = r.get(("statement",))
    texts = statement.items() if isinstance(statement, dict) else [(None, statement)]
    found = []
    for lang, text in texts:
        path = ("statement", lang) if lang is not None else ("statement",)
        for match in REFERENCE.finditer(str(text)):
            label = match.group(1)
            if not LABEL.fullmatch(label):
                raise r.error(path, f"{match.group(0)!r} is not a figure reference",
                              hint="write {fig:label} with the label of a figure: key")
            found.append(m.FigureReference(label, dotted(path), r.line(path)))
    return tuple(found)


def check_figure_labels(exercises: Iterable[m.Exercise]) -> None:
    """Raise a located ExerciseError for a label given twice or a reference to no figure."""
    exercises = list(exercises)
    owners: dict[str, m.Exercise] = {}
    for exercise in exercises:
        if exercise.figure is None:
            continue
        label = exercise.figure.label
        if label in owners:
            raise ExerciseError("figure.label", f"the figure label {label!r} is also used by "
                                f"{_where(owners[label])}", file=_file(exercise),
                                line=exercise.figure.line, hint="give each figure its own label")
        owners[label] = exercise
    for exercise in exercises:
        for reference in exercise.figure_references:
            if reference.label not in owners:
                known = ", ".join(sorted(owners)) or "none"
                raise ExerciseError(reference.key, f"{{fig:{reference.label}}} names no figure "
                                    "of this set", file=_file(exercise), line=reference.line,
                                    hint=f"figure labels in the set: {known}")


def _file(exercise: m.Exercise) -> str | None:
    return str(exercise.source) if exercise.source is not None else None


def _where(exercise: m.Exercise) -> str:
    return f"{_file(exercise) or exercise.id}"


def has_figure(exercise: m.Exercise) -> bool:
    """Whether the exercise has a figure (body and robot exercises do)."""
    return exercise.kind in ("body", "robot")
