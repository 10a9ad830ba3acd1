"""Results of the CSE form whose expanded expressions are made only when someone reads them.

In: the results that are ready (``ready``: kinematics, the ``cse`` blocks, ...) and the
quantities held as CSE blocks (``blocks``: {key: :class:`~robodyn.solvers.robots.cse.program.CSEBlock`}),
optionally with ``values`` {symbol: number} to put into every block (matched by name).
Out: :class:`LazyResults`, a read-only mapping with every key of both. Reading one of the
blocks' keys expands that block (temporaries substituted back, the values put in first, so
the zeros they make collapse the temporaries before anything grows) once and keeps it.

Why: the compact JSON (``results.cse``) needs none of the expansions, and the Panda's
expanded C alone is most of a minute of sympy; ``--expand``, the readable render and the
checking of a key read the ones they need. The numbers with ``values`` come from the same
blocks, so the model is built once (the values are exact Rationals, as
:func:`~robodyn.solvers.robots.symbols.substituted_robot` makes them for a baked build).
Pickled (the solution cache), only the blocks are stored, never the expansions.
"""

from __future__ import annotations

import copy
from typing import Any, Callable, Iterator, Mapping

import sympy as sp

from robodyn.solvers.robots.cse.program import CSEBlock
from robodyn.solvers.robots.symbols import by_name, exact_values

__all__ = ["LazyResults", "expanded_with"]


def expanded_with(block: CSEBlock, named: Mapping[str, sp.Expr]) -> sp.ImmutableMatrix:
    """``block``'s outputs with its temporaries substituted back and the symbols named in
    ``named`` replaced by their values (before the temporaries grow)."""
    mapping: dict[sp.Symbol, sp.Expr] = {}
    if named:
        mapping = {s: named[s.name] for s in block.symbols_read() if s.name in named}
    for temp, expr in block.assignments:
        mapping[temp] = expr.xreplace(mapping)
    return sp.ImmutableMatrix(block.outputs.xreplace(mapping))


class LazyResults(Mapping):
    """A read-only mapping: ``ready`` as given, ``blocks`` expanded on first reading."""

    is_read_only = True   # a Solution keeps it as it is (no copy, which would expand all)

    def __init__(self, ready: Mapping[str, Any], blocks: Mapping[str, CSEBlock],
                 values: Mapping[sp.Symbol, Any] | None = None, order: list[str] | None = None):
        """``order``: the keys in the order to iterate (default ``ready``'s, then ``blocks``')."""
        self._ready = dict(ready)
        self._blocks = {key: block for key, block in blocks.items() if key not in self._ready}
        self._order = list(order) if order is not None else [*self._ready, *self._blocks]
        if sorted(self._order) != sorted([*self._ready, *self._blocks]):
            raise ValueError("order must list every key once")
        self._named = by_name(exact_values(values)) if values else {}
        self._transforms: tuple[Callable[[str, Any], Any], ...] = ()
        self._expanded: dict[str, Any] = {}

    def mapped(self, transform: Callable[[str, Any], Any]) -> "LazyResults":
        """The same results with ``transform(key, value)`` applied to each on reading (e.g.
        SI -> the exercise's units); ``transform`` must pickle (a module-level function or a
        ``functools.partial`` of one) for the solution cache."""
        other = copy.copy(self)
        other._transforms = self._transforms + (transform,)
        other._expanded = {}
        return other

    def __getitem__(self, key: str) -> Any:
        if key in self._ready and not self._transforms:
            return self._ready[key]
        if key not in self._expanded:
            value = self._ready[key] if key in self._ready else \
                expanded_with(self._blocks[key], self._named)
            for transform in self._transforms:
                value = transform(key, value)
            self._expanded[key] = value
        return self._expanded[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._order)

    def __len__(self) -> int:
        return len(self._ready) + len(self._blocks)

    def __contains__(self, key: object) -> bool:
        return key in self._ready or key in self._blocks

    def __repr__(self) -> str:
        return f"LazyResults({sorted(self)})"

    def __getstate__(self) -> dict:
        return {"ready": self._ready, "blocks": self._blocks, "named": self._named,
                "order": self._order, "transforms": self._transforms}

    def __setstate__(self, state: dict) -> None:
        self._ready, self._blocks = state["ready"], state["blocks"]
        self._named, self._order = state["named"], state["order"]
        self._transforms, self._expanded = state["transforms"], {}
