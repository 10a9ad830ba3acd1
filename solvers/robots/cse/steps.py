"""The CSE form of a robot's dynamic model, for robots too big to read expanded.

In: a robot exercise. Out: the results ``tau``, ``M``, ``C`` (Christoffel), ``G`` (gravity
alone), ``tool_wrench_torque`` (J_eᵀ w, with a tool wrench) (nested expressions, exact), ``cse``
({quantity: {"temporaries": [(name, expr)], "outputs": matrix}}) and the steps that show the
temporaries, then the outputs, as SYMORO and SymPyBotics print them. The model comes from
:func:`robodyn.solvers.robots.cse.model.fast_model`, built once: the expanded quantities and
the numbers with ``values`` are :class:`~robodyn.solvers.robots.cse.lazy.LazyResults`, made
from the blocks only when read (the compact JSON reads none of them).
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.robots.cse.lazy import LazyResults
from robodyn.solvers.robots.cse.program import CSEBlock
from robodyn.solvers.robots.cse.model import fast_model
from robodyn.solvers.exercise.model import Robot
from robodyn.solvers.robots.symbols import robot_symbols
from robodyn.solvers.steps import Note, Step, section

__all__ = ["QUANTITIES", "cse_results"]

QUANTITIES = ("tau", "M", "C", "G")


def cse_results(robot: Robot, values, tau: bool, matrices: bool, before=None, after=None
                ) -> tuple[LazyResults, list[Step], list[Note], LazyResults]:
    """(results, steps, notes, numeric) of the CSE form: τ if ``tau``, M, C, G if ``matrices``.

    ``before`` and ``after`` (results already made: kinematics; the drive train's terms) go
    into ``results`` as they are, before the quantities and after ``cse``."""
    quantities = [q for q in QUANTITIES if (tau if q == "tau" else matrices)]
    if robot.has_wrench and (tau or matrices):
        quantities.append("tool_wrench_torque")
    symbolic = fast_model(robot)
    blocks: dict[str, CSEBlock] = {}
    steps: list[Step] = [section("fast.cse")]
    cse: dict = {}
    taken = {symbol.name for symbol in robot_symbols(robot)}
    for quantity in quantities:
        block = blocks[quantity] = _renamed(getattr(symbolic, quantity), taken)
        cse[quantity] = {"temporaries": list(block.assignments), "outputs": block.outputs}
        steps.append(Step(f"fast.block.{quantity}", labels={"quantity": quantity},
                          data={"assignments": tuple(block.assignments), "outputs": block.outputs}))
    before, after = dict(before or {}), dict(after or {})
    order = [*before, *blocks, "cse", *after]
    results = LazyResults({**before, "cse": cse, **after}, blocks, order=order)
    numeric = LazyResults({}, blocks if values else {}, values)
    return results, steps, [Note("note.cse_form")], numeric


def _renamed(block: CSEBlock, taken: set[str]) -> CSEBlock:
    """Temporaries renamed t1, t2, ... in order (another letter if t is taken), for reading."""
    base = next(letter for letter in ("t", "u", "w", "z", "chi")
                if not any(name.startswith(letter) and name[len(letter):].isdigit() for name in taken))
    mapping = {temp: sp.Symbol(f"{base}{k}", real=True)
               for k, (temp, _) in enumerate(block.assignments, start=1)}
    assignments = tuple((mapping[temp], expr.xreplace(mapping)) for temp, expr in block.assignments)
    return CSEBlock(assignments, sp.ImmutableMatrix(block.outputs.xreplace(mapping)))
