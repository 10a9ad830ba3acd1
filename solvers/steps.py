"""The Step and Solution records shared by every solver.

A solver never formats text. It records each intermediate result as a :class:`Step`:

- ``key`` names the kind of step (``ne.outward.omega.revolute``, ``body.steiner``...); the
  renderer looks the key up in ``templates/formulas/*.yaml`` (the general formula, LaTeX)
  and ``templates/i18n/<lang>/*.yaml`` (the sentence that introduces it);
- ``labels`` fills the placeholders of that formula and sentence (``{"i": 2, "p": 1}``);
- ``forms`` are the successive right-hand sides after the general formula: the
  substituted form, unevaluated (``MatMul(R, omega, evaluate=False)``) so the matrices show
  as in the source, then partial results; the last form is the result;
- ``data`` carries named extra values a sentence may quote (a density, a bound...); a
  numeric result's ``data["unit"]`` is its unit string (``"g*mm^2"``), or one unit per
  entry nested like the result (``["N*m", "N"]``, as ``numeric_units`` gives them), which
  the documents write after the number; ``data["values"]`` of :class:`Quantity` values
  lists the values given, with their units.

A key starting with ``section.`` opens a section (its title comes from i18n).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Mapping

from robodyn.solvers.pickling import reduce_frozen

__all__ = ["Step", "Note", "Solution", "section"]


def _frozen(mapping: Mapping[str, Any] | None) -> Mapping[str, Any]:
    if getattr(mapping, "is_read_only", False):   # e.g. results computed on first reading
        return mapping
    return MappingProxyType(dict(mapping or {}))


@dataclass(frozen=True)
class Step:
    """One worked step: a general formula (by key), its substituted forms, its result."""

    key: str
    labels: Mapping[str, Any] = field(default_factory=dict)
    forms: tuple[Any, ...] = ()
    data: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "labels", _frozen(self.labels))
        object.__setattr__(self, "data", _frozen(self.data))
        object.__setattr__(self, "forms", tuple(self.forms))

    __reduce__ = reduce_frozen   # MappingProxyType does not pickle

    @property
    def result(self) -> Any:
        """The last form, or None for a step that only states something."""
        return self.forms[-1] if self.forms else None

    @property
    def is_section(self) -> bool:
        return self.key.startswith("section.")


def section(key: str, **labels: Any) -> Step:
    """A step that opens a section titled by ``section.<key>`` in the i18n files."""
    return Step(key=f"section.{key}", labels=labels)


@dataclass(frozen=True)
class Note:
    """A remark attached to a solution, e.g. where the source document differs.

    ``key`` selects the sentence in i18n (``note.source_differs``); ``data`` fills it.
    """

    key: str
    data: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "data", _frozen(self.data))

    __reduce__ = reduce_frozen   # MappingProxyType does not pickle


@dataclass(frozen=True)
class Solution:
    """What a solver returns: results by name (sympy objects), ordered steps, numbers.

    ``results`` keys follow the JSON contract (``mass``, ``inertia``, ``tau``, ``M``...).
    ``numeric`` holds the same keys evaluated with the exercise's ``values`` (in its units).
    """

    exercise: Any
    results: Mapping[str, Any]
    steps: tuple[Step, ...] = ()
    numeric: Mapping[str, Any] = field(default_factory=dict)
    notes: tuple[Note, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "results", _frozen(self.results))
        object.__setattr__(self, "numeric", _frozen(self.numeric))
        object.__setattr__(self, "steps", tuple(self.steps))
        object.__setattr__(self, "notes", tuple(self.notes))

    __reduce__ = reduce_frozen   # MappingProxyType does not pickle
