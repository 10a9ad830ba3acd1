"""Result paths -> the step of the worked solution that produced each value (pure data).

In: a :class:`~robodyn.solvers.steps.Solution`. Out: :func:`departures`, a mapping from every
gradable result path, whole (``tau``, ``inertia.1``, ``numeric.mass``) and entry
(``tau.1``, ``center_of_mass.3``, ``M.1.1``), to a :class:`Departure`: the step's key and
labels (its i18n sentence and general formula), the section it is in, and the key's value
at that path. The feedback documents name that step where a student's work first departs
from the key (``ItemResult.departs``).

The rules, with no knowledge of any solver's step keys:

- a whole result is produced by the first step whose result is that value (the same sympy
  object, or, per frame, the frame's entry of a step that gives one value per frame); a
  zero result by the last such step (a zero vector is also the starting value of many
  recursions);
- an entry is produced by a step of the same section, no later than the whole result's,
  whose scalar result is the entry's value (``z_C`` by the integral of ``z``); when several
  entries share a value and as many steps give it, they are matched in order (``I_xx`` and
  ``I_yy`` of a cone); a zero entry, or one no scalar step gives, points at the whole
  result's step.

>>> import sympy as sp
>>> from robodyn.solvers.steps import Solution, Step, section
>>> h = sp.Symbol("h", positive=True)
>>> p = sp.ImmutableMatrix([0, 0, h / 4])
>>> steps = (section("body.center_of_mass"), Step("body.com.integral", {"axis": "x"}, (sp.S(0),)),
...          Step("body.com.integral", {"axis": "z"}, (h / 4,)), Step("body.com.result", {}, (p,)))
>>> found = departures(Solution(None, {"center_of_mass": p}, steps))
>>> found["center_of_mass.3"].step, dict(found["center_of_mass.3"].labels), found["center_of_mass.1"].step
('body.com.integral', {'axis': 'z'}, 'body.com.result')
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterator, Mapping

import sympy as sp

__all__ = ["Departure", "departures"]


@dataclass(frozen=True)
class Departure:
    """The step that produced a result path's value; plain data (it pickles with the key)."""

    step: str                                  # the step's key (its sentence and formula in templates/)
    index: int                                 # its position in the solution's steps
    labels: Mapping[str, Any] = field(default_factory=dict)
    section: str | None = None                 # the section it is in, without ``section.``
    section_labels: Mapping[str, Any] = field(default_factory=dict)
    value: Any = None                          # the key's value at this path (an entry for an entry)
    whole: bool = True                         # the step computes the whole result, not the entry


def _is_value(value: Any) -> bool:
    return isinstance(value, sp.Basic) and not isinstance(value, sp.logic.boolalg.BooleanAtom)


def _zero(value: Any) -> bool:
    if isinstance(value, sp.MatrixBase):
        return all(entry == 0 for entry in value)
    return value == 0


def _paths(results: Mapping, prefix: str = "") -> Iterator[tuple[str, str | None, Any]]:
    """``(path, frame, value)`` of every gradable whole result (frame for per-frame results)."""
    for name, value in results.items():
        if isinstance(value, Mapping):
            for frame, inner in value.items():
                if _is_value(inner):
                    yield f"{prefix}{name}.{frame}", str(frame), inner
        elif _is_value(value) and not isinstance(value, bool):
            yield f"{prefix}{name}", None, value


def _plain_labels(mapping: Mapping) -> dict[str, Any]:
    """The values a sentence may quote: texts, numbers and sympy scalars (no tables, no Text)."""
    return {name: value for name, value in mapping.items()
            if isinstance(value, (str, int)) or (_is_value(value) and not isinstance(value, sp.MatrixBase))}


@dataclass
class _Index:
    """The steps' results by value: value -> [(step index, frame or None)]."""

    steps: tuple
    sections: list[int]                          # step index -> index of its section step (-1: none)
    by_value: dict[Any, list[tuple[int, str | None]]]

    @classmethod
    def of(cls, steps) -> "_Index":
        sections, by_value, current = [], {}, -1
        for index, step in enumerate(steps):
            if step.is_section:
                current = index
            sections.append(current)
            result = step.result
            if isinstance(result, Mapping):
                for frame, value in result.items():
                    if _is_value(value):
                        by_value.setdefault(value, []).append((index, str(frame)))
            elif _is_value(result):
                by_value.setdefault(result, []).append((index, None))
        return cls(tuple(steps), sections, by_value)

    def departure(self, index: int, value: Any, whole: bool = True) -> Departure:
        step = self.steps[index]
        section = self.sections[index]
        head = self.steps[section] if section >= 0 else None
        return Departure(step.key, index, _plain_labels({**dict(step.data), **dict(step.labels)}),
                         head.key.removeprefix("section.") if head is not None else None,
                         _plain_labels(head.labels) if head is not None else {}, value, whole)

    def whole(self, value: Any, frame: str | None) -> int | None:
        found = [index for index, at in self.by_value.get(value, ()) if at is None or at == frame]
        if frame is not None:   # a frame's result: a step of that frame first
            own = [index for index in found if str(self.steps[index].labels.get("frame")) == frame
                   or isinstance(self.steps[index].result, Mapping)]
            found = own or found
        if not found:
            return None
        return found[-1] if _zero(value) else found[0]


def _entries(value: sp.MatrixBase) -> list[tuple[str, Any]]:
    rows, cols = value.shape
    if 1 in (rows, cols):
        return [(str(n + 1), entry) for n, entry in enumerate(value)]
    return [(f"{i + 1}.{j + 1}", value[i, j]) for i in range(rows) for j in range(cols)]


def departures(solution) -> dict[str, Departure]:
    """Every gradable result path of ``solution`` -> the step that produced its value."""
    index = _Index.of(solution.steps)
    found: dict[str, Departure] = {}
    wholes = list(_paths(solution.results)) + list(_paths(solution.numeric, "numeric."))
    for path, frame, value in wholes:
        at = index.whole(value, frame)
        if at is None:
            continue
        found[path] = index.departure(at, value)
        if not isinstance(value, sp.MatrixBase):
            continue
        entries = _entries(value)
        section = index.sections[at]
        for entry, (name, entry_value) in enumerate(entries):
            if _zero(entry_value):
                found[f"{path}.{name}"] = index.departure(at, entry_value, whole=True)
                continue
            steps = [n for n, frame_of in index.by_value.get(entry_value, ())
                     if frame_of is None and n <= at and index.sections[n] == section
                     and not isinstance(index.steps[n].result, sp.MatrixBase)]
            if not steps:
                found[f"{path}.{name}"] = index.departure(at, entry_value, whole=True)
                continue
            rank = sum(1 for other in entries[:entry] if other[1] == entry_value)
            found[f"{path}.{name}"] = index.departure(steps[min(rank, len(steps) - 1)], entry_value,
                                                      whole=False)
    return found
