"""The CSE form's results without the expanded expressions: what the JSON carries by default.

In: a :class:`~robodyn.solvers.steps.Solution` in the CSE form (its ``results`` hold
``cse``: ``{quantity: {"temporaries": [(t, expr)], "outputs": matrix}}`` beside the same
quantities expanded into full expressions). Out: ``results`` and ``numeric`` with the
expanded quantities left out, each one carried only by its temporaries and outputs; with
``values`` and no ``state``, ``numeric["cse"]`` holds the same temporaries with the values
put in (exact) and the outputs in the exercise's ``units``. Expanded, the Panda's
τ, M, C and G are over 15 MB of text; in temporaries they are a few hundred kB
(docs/json-output.md, "Compact and expanded").
"""

from __future__ import annotations

from typing import Any, Mapping

import sympy as sp

from robodyn.solvers.numeric_units import robot_in_units
from robodyn.solvers.steps import Solution

__all__ = ["is_cse", "compact_results", "compact_numeric"]


def is_cse(solution: Solution) -> bool:
    """Whether ``solution`` is in the CSE form (its results carry ``cse``)."""
    return isinstance(solution.results.get("cse"), Mapping)


def compact_results(solution: Solution) -> dict[str, Any]:
    """``results`` without the quantities that ``results["cse"]`` already carries."""
    blocks = solution.results["cse"]
    results = solution.results   # by key: reading a block's quantity would expand it
    return {key: results[key] for key in results if key not in blocks}


def compact_numeric(solution: Solution) -> dict[str, Any]:
    """``numeric`` without the expanded quantities. At a ``state`` (every entry a number,
    already small) it is unchanged; with ``values`` alone the quantities come back as
    ``numeric["cse"]``: the temporaries with the values put in, the outputs in units."""
    blocks = solution.results["cse"]
    numeric = solution.numeric   # read by key only: its quantities may expand on reading
    problem = solution.exercise.problem
    if not numeric or getattr(problem, "state", None) is not None:
        return dict(numeric)
    named = {getattr(k, "name", str(k)): v for k, v in problem.values.items()}
    compact = {key: numeric[key] for key in numeric if key not in blocks}
    compact["cse"] = {quantity: _with_values(solution.exercise, quantity, block, named)
                      for quantity, block in blocks.items() if quantity in numeric}
    return compact


def _with_values(exercise, quantity: str, block: Mapping, named: Mapping[str, sp.Expr]) -> dict:
    temporaries = []
    for temp, expr in block["temporaries"]:
        mapping = {s: named[s.name] for s in expr.free_symbols if s.name in named}
        temporaries.append((temp, expr.xreplace(mapping) if mapping else expr))
    outputs = sp.ImmutableMatrix(block["outputs"])
    mapping = {s: named[s.name] for s in outputs.free_symbols if s.name in named}
    outputs = outputs.xreplace(mapping) if mapping else outputs
    # SI -> the exercise's units, entry by entry (the factor is 1 without ``units``)
    outputs = robot_in_units(exercise, {quantity: outputs})[quantity]
    return {"temporaries": temporaries, "outputs": outputs}
