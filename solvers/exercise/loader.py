"""Exercise YAML -> validated, frozen :class:`~robodyn.solvers.exercise.model.Exercise`.

``load_exercise(path)`` reads with ``yaml.safe_load`` semantics (see :mod:`yaml_source`),
rejects unknown keys, checks shapes, and parses every formula with robodyn's own parser.
Any problem is an :class:`ExerciseError` with the file, line and key and a hint.

This module is the common part: the top-level keys, texts, points, ``want``, concept
exercises and the symbol roles; a body's keys are read by :mod:`load_body`, a robot's by
:mod:`load_robot`.

Symbols are real; names used as masses, densities, dimensions, lengths of the DH table,
centres of mass, principal inertias or the size of gravity are positive. Joint variables
are real and never positive.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import sympy as sp

from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise import model as m
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.exercise.figure_labels import figure_name, figure_references
from robodyn.solvers.exercise.files import find_files
from robodyn.solvers.exercise.grading_policy import GRADING_KEYS, read_grading
from robodyn.solvers.exercise.yaml_source import read_yaml
from robodyn.solvers.time_limit import stage
from robodyn.solvers.variants.spec import VARIANT_KEYS, read_variants

__all__ = ["load_exercise", "is_exercise_file", "exercise_files", "SymbolRoles"]

_TOP_KEYS = ("id", "number", "title", "statement", "kind", "figure") + GRADING_KEYS + VARIANT_KEYS
_KIND_KEYS = {
    "concept": ("answer", "keywords"),
    "body": ("body", "frames", "want", "values", "units"),
    "robot": ("robot", "method", "want", "values", "state", "units"),
}


def load_exercise(path: str | Path) -> m.Exercise:
    """Load and validate one exercise file (named as the stage ``loading <path>`` for a
    time-limit message)."""
    with stage(f"loading {path}"):
        data, lines = read_yaml(path)
        name = str(path)
        # First pass: learn which names play a positive role; second: build with final symbols.
        roles = SymbolRoles()
        _build(FieldReader(data, lines, name, roles.provisional), roles, Path(path))
        symbols = roles.final_symbols()
        return _build(FieldReader(data, lines, name, lambda n: symbols[n]), roles, Path(path), symbols)


def exercise_files(paths, *, recursive: bool = False, hint: str | None = None) -> list[Path]:
    """The exercise files named in ``paths`` or found in its folders (``*.yaml``/``*.yml``,
    sorted; answer files are skipped). A path that does not exist is an ExerciseError."""
    return find_files(paths, suffixes=(".yaml", ".yml"), recursive=recursive,
                      keep=is_exercise_file, hint=hint)


def is_exercise_file(path: str | Path) -> bool:
    """Used when scanning folders: every YAML file but an answer file (a mapping with a
    top-level ``student``), so an exercise with a mistyped ``kind`` is reported by the load,
    never silently left out of a set."""
    try:
        data, _ = read_yaml(path)
    except ExerciseError:
        return True  # let the real load report the problem
    return not (isinstance(data, dict) and "student" in data)


class SymbolRoles:
    """Collects the names of a file and which of them must be positive (``joint`` names,
    the joint variables, never are)."""

    def __init__(self) -> None:
        self.names: dict[str, sp.Symbol] = {}
        self.positive: set[str] = set()
        self.joint: set[str] = set()

    def provisional(self, name: str) -> sp.Symbol:
        return self.names.setdefault(name, sp.Symbol(name, real=True))

    def mark_positive(self, *exprs: Any) -> None:
        for expr in exprs:
            if isinstance(expr, sp.Basic):
                self.positive.update(s.name for s in expr.free_symbols)

    def final_symbols(self) -> dict[str, sp.Symbol]:
        result = {}
        for name in self.names:
            positive = name in self.positive and name not in self.joint
            result[name] = sp.Symbol(name, positive=True) if positive else sp.Symbol(name, real=True)
        return result


def _build(r: FieldReader, roles: SymbolRoles, path: Path,
           symbols: dict[str, sp.Symbol] | None = None) -> m.Exercise:
    if not isinstance(r.data, dict):
        raise r.error((), "an exercise file must be a YAML mapping",
                      hint="start with 'id: ...', 'kind: ...' lines, not a list or a plain value")
    top = r.data
    if "kind" not in top:
        raise r.error((), "missing key 'kind'", hint="add 'kind: concept', 'kind: body' or 'kind: robot'")
    kind = r.string(("kind",), ("concept", "body", "robot"))
    r.mapping((), _TOP_KEYS + _KIND_KEYS[kind], required=("id", "kind", "statement"))
    exercise_id = r.string(("id",))
    number = r.integer(("number",)) if "number" in top else None
    title = _text(r, ("title",)) if "title" in top else m.Text(es=exercise_id, en=exercise_id)
    statement = _text(r, ("statement",))
    grading = read_grading(r, kind)
    figure = figure_name(r, kind, _text) if "figure" in top else None
    if kind == "concept":
        problem: m.Problem = _concept(r)
    elif kind == "body":   # each kind's reader is imported when an exercise of it is read
        from robodyn.solvers.exercise.load_body import body_problem
        problem = body_problem(r, roles, _want(r, m.BODY_WANTS))
    else:
        from robodyn.solvers.exercise.load_robot import robot_problem
        problem = robot_problem(r, roles, _want(r, m.ROBOT_WANTS))
    return m.Exercise(id=exercise_id, number=number, title=title, statement=statement, kind=kind,
                      problem=problem, source=path, points=grading.points, symbols=symbols or {},
                      grading=grading, figure=figure, figure_references=figure_references(r),
                      variants=read_variants(r, problem))


def _text(r: FieldReader, path: tuple) -> m.Text:
    value = r.get(path)
    if isinstance(value, dict):
        r.mapping(path, ("es", "en"))
        if not value:
            raise r.error(path, "give the text in at least one language", hint="es: ... and/or en: ...")
        return m.Text(**{lang: r.string(path + (lang,)) for lang in value})
    text = r.string(path)
    return m.Text(es=text, en=text)


def _want(r: FieldReader, allowed: tuple[str, ...]) -> tuple[str, ...]:
    if not r.has(("want",)):
        return allowed
    items = r.sequence(("want",))
    return tuple(r.string(("want", i), allowed) for i in range(len(items)))


def _concept(r: FieldReader) -> m.ConceptProblem:
    if not r.has(("answer",)):
        raise r.error((), "missing key 'answer'", hint="a concept exercise gives its model answer")
    keywords = ()
    if r.has(("keywords",)):
        items = r.sequence(("keywords",))
        keywords = tuple(r.string(("keywords", i)) for i in range(len(items)))
    return m.ConceptProblem(answer=_text(r, ("answer",)), keywords=keywords)
