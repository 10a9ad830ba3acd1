"""How an exercise is graded: ``points``, ``partial``, ``follow_through`` and ``depends``.

These top-level keys belong to every exercise kind (docs/exercise-format.md#grading):

- ``points``: item path -> points (default 1 each);
- ``partial``: ``terms`` (default: an expression earns credit term by term, a vector or
  matrix by its entries, each entry by its terms), ``entries`` (a vector or matrix by its
  entries, an expression all or nothing) or ``none`` (all or nothing);
- ``follow_through``: the fraction of an item's points earned by an answer that is wrong
  but equals the key recomputed from the student's own earlier answers (default 1; 0 turns
  follow-through off);
- ``depends``: result -> the results it is computed from, overriding the kind's default
  chain (:data:`~robodyn.solvers.exercise.model.FOLLOW_THROUGH_RELATIONS`); a relation
  can only be one that robodyn knows how to recompute, ``[]`` removes it.
"""

from __future__ import annotations

from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader

__all__ = ["GRADING_KEYS", "read_grading"]

GRADING_KEYS = ("points", "partial", "follow_through", "depends")


def read_grading(r: FieldReader, kind: str) -> m.Grading:
    """The grading policy of the exercise read by ``r`` (defaults for absent keys)."""
    top = r.data
    points = _points(r) if "points" in top else {}
    partial = r.string(("partial",), m.PARTIAL_CREDITS) if "partial" in top else "terms"
    follow = 1.0
    if "follow_through" in top:
        follow = float(r.number(("follow_through",)))
        if not 0 <= follow <= 1:
            raise r.error(("follow_through",), f"{follow:g} is not a fraction between 0 and 1",
                          hint="follow_through: 1 gives full credit, 0.5 half, 0 none")
    relations = m.FOLLOW_THROUGH_RELATIONS.get(kind, {})
    depends = {result: tuple(deps) for result, deps in relations.items()}
    if "depends" in top:
        depends.update(_depends(r, relations))
    return m.Grading(points=points, partial=partial, follow_through=follow,
                     depends={result: deps for result, deps in depends.items() if deps})


def _points(r: FieldReader) -> dict[str, float]:
    value = r.get(("points",))
    if not isinstance(value, dict):
        raise r.error(("points",), "expected a mapping item: points", hint="e.g. points: {tau.1: 2}")
    result = {}
    for item in value:
        number = r.number(("points", item))
        if number < 0:
            raise r.error(("points", item), "points cannot be negative")
        result[str(item)] = float(number)
    return result


def _depends(r: FieldReader, relations: dict[str, tuple[str, ...]]) -> dict[str, tuple[str, ...]]:
    if not relations:
        raise r.error(("depends",), "this kind of exercise has no results that follow from others")
    value = r.mapping(("depends",), tuple(relations))
    found: dict[str, tuple[str, ...]] = {}
    for result in value:
        allowed = relations[result]
        items = r.sequence(("depends", result))
        deps = tuple(r.string(("depends", result, i)) for i in range(len(items)))
        for i, dep in enumerate(deps):
            if dep not in allowed:
                raise r.error(("depends", result, i), f"{result} cannot be recomputed from {dep!r}",
                              hint=f"{result} follows from {', '.join(allowed)}")
        found[str(result)] = deps
    return found
