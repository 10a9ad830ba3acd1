"""Item paths -> the key values they address: ``M.1.2`` is entry (1, 2) of ``M``.

>>> import sympy as sp
>>> from robodyn.solvers.checking.keys import AnswerKey
>>> m = sp.Symbol("m", positive=True)
>>> key = AnswerKey("e1", "robot", {"m": m}, {"G": sp.ImmutableMatrix([0, m, 0])}, {}, {})
>>> resolve(key, "G.2").value, resolve(key, "G.4")
(m, None)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterator

import sympy as sp

from robodyn.solvers.checking.keys import AnswerKey

__all__ = ["Target", "resolve", "known_items", "answer_items"]

_CONTRACT_RESULTS = frozenset({"mass", "center_of_mass", "inertia_com", "inertia", "tau", "M", "C", "G",
                               "tool_wrench_torque", "friction", "M_motor",
                               "kinetic_energy", "potential_energy", "numeric"})
_QUANTITY_OF = {"mass": "mass", "center_of_mass": "length", "center_of_mass_in": "length",
                "inertia_com": "inertia", "inertia": "inertia"}


@dataclass(frozen=True)
class Target:
    """The key value an item path addresses: ``M.1.2`` is entry (1, 2) of ``M``."""

    path: str
    base: str                 # the whole result's path (``M``, ``inertia.1``, ``numeric.mass``)
    value: Any                # sympy Expr or ImmutableMatrix
    entry: tuple[int, ...] | None = None
    numeric: bool = False
    quantity: str | None = None


def resolve(key: AnswerKey, item: str) -> Target | None:
    """The key value of an item path, or None when the exercise has no such result."""
    parts = item.split(".")
    numeric = parts[0] == "numeric"
    node: Any = key.numeric if numeric else key.results
    parts = parts[1:] if numeric else parts
    consumed: list[str] = []
    while isinstance(node, dict):
        for n in range(len(parts), 0, -1):
            name = ".".join(parts[:n])
            if name in node:
                node, consumed, parts = node[name], consumed + [name], parts[n:]
                break
        else:
            return None
    if not consumed or isinstance(node, bool) or not isinstance(node, sp.Basic):
        return None
    base = ".".join((["numeric"] if numeric else []) + consumed)
    quantity = _QUANTITY_OF.get(consumed[0]) if numeric else None
    if not parts:
        return Target(item, base, node, None, numeric, quantity)
    if not isinstance(node, sp.MatrixBase) or not all(p.isdigit() for p in parts):
        return None
    indices = [int(p) for p in parts]
    rows, cols = node.shape
    if len(indices) == 1 and 1 in (rows, cols):
        i = indices[0]
        if not 1 <= i <= rows * cols:
            return None
        return Target(item, base, node[i - 1], (i,), numeric, quantity)
    if len(indices) == 2 and 1 <= indices[0] <= rows and 1 <= indices[1] <= cols:
        return Target(item, base, node[indices[0] - 1, indices[1] - 1], tuple(indices), numeric, quantity)
    return None


def known_items(key: AnswerKey) -> list[str]:
    """Whole paths of the gradable results (for the message of an unknown item)."""
    def walk(node: Any, prefix: str) -> Iterator[str]:
        for name, value in node.items():
            path = f"{prefix}{name}"
            if isinstance(value, dict):
                yield from walk(value, path + ".")
            elif isinstance(value, sp.Basic) and not isinstance(value, bool):
                yield path
    found = list(walk(key.results, "")) + list(walk(key.numeric, "numeric."))
    # the contract's paths first (docs/answers.md), solver extras (T0, com0...) after
    order = {path: n for n, path in enumerate(found)}
    return sorted(found, key=lambda path: (path.split(".")[0] not in _CONTRACT_RESULTS, order[path]))


def answer_items(key: AnswerKey) -> list[str]:
    """Every path a student may answer: the whole results (:func:`known_items`), then the
    entries of each matrix or vector among them (``M.1.2``, ``G.3``, ``inertia.1.2.3``)."""
    whole = known_items(key)
    entries = []
    for path in whole:
        value = resolve(key, path).value
        if isinstance(value, sp.MatrixBase):
            rows, cols = value.shape
            if 1 in (rows, cols):
                entries += [f"{path}.{i}" for i in range(1, rows * cols + 1)]
            else:
                entries += [f"{path}.{i}.{j}" for i in range(1, rows + 1) for j in range(1, cols + 1)]
    return whole + entries
