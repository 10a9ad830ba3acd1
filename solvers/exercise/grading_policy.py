"""How an exercise is graded: ``points``, ``partial``, ``follow_through``, ``depends`` and ``tolerance``.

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
  can only be one that robodyn knows how to recompute, ``[]`` removes it;
- ``tolerance``: the relative tolerance of the ``numeric.<path>`` answers, a number for the
  whole exercise (``tolerance: 0.01``) or a mapping item path -> number, like ``points``
  (``tolerance: {numeric.mass: 0.01}``); each strictly between 0 and 1 (default 1e-3,
  :class:`~robodyn.solvers.checking.results.Settings`).
"""

from __future__ import annotations

from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader

__all__ = ["GRADING_KEYS", "read_grading"]

GRADING_KEYS = ("points", "partial", "follow_through", "depends", "tolerance")
_TOLERANCE_HINT = "e.g. tolerance: 0.01 (1 %) or tolerance: {numeric.mass: 0.01}"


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
    tolerance, item_tolerances = _tolerance(r) if "tolerance" in top else (None, {})
    return m.Grading(points=points, partial=partial, follow_through=follow,
                     depends={result: deps for result, deps in depends.items() if deps},
                     tolerance=tolerance, item_tolerances=item_tolerances)


def _tolerance(r: FieldReader) -> tuple[float | None, dict[str, float]]:
    """``tolerance: 0.01`` -> (0.01, {}); ``tolerance: {numeric.mass: 0.01}`` -> (None, {...})."""
    value = r.get(("tolerance",))
    if not isinstance(value, dict):
        if isinstance(value, (list, bool)) or value is None:
            raise r.error(("tolerance",), "expected a number or a mapping item: tolerance",
                          hint=_TOLERANCE_HINT)
        return _fraction(r, ("tolerance",)), {}
    found = {}
    for item in value:
        if not str(item).startswith("numeric."):
            raise r.error(("tolerance", item), f"{item} is not a numeric item: a tolerance applies "
                                               "to numeric.<path> answers", hint=_TOLERANCE_HINT)
        found[str(item)] = _fraction(r, ("tolerance", item))
    return None, found


def _fraction(r: FieldReader, path: tuple) -> float:
    number = float(r.number(path))
    if not 0 < number < 1:
        raise r.error(path, f"{number:g} is not a relative tolerance between 0 and 1 (both excluded)",
                      hint=_TOLERANCE_HINT)
    return number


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
