"""The documents' c/s abbreviations, and the parameters whose names would read as one.

A joint whose variable's name ends in its own 1-based index (``theta2`` for joint 2, ``d1``
for joint 1) gets the textbook abbreviations c₂ = cos θ₂, s₂₃ = sin(θ₂ + θ₃)
(docs/notation.md). A parameter named ``c2``, ``s_1`` or ``c12`` would print as one of them
with another meaning, so a robot exercise with such a name is refused (exit 2) at the field
that first uses it, with a hint to rename it; robodyn never picks another abbreviation.
"""

from __future__ import annotations

import re
from typing import Any, Iterable

import sympy as sp

from robodyn.solvers.exercise.field_reader import FieldReader

__all__ = ["joint_indices", "check_abbreviation_clash"]

_ABBREVIATION = re.compile(r"([cs])_?(\d+)")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def joint_indices(joint_variables: Iterable[sp.Symbol]) -> dict[sp.Symbol, str]:
    """The joints that get c/s notation: those whose names end in their 1-based index.

    ``joint_variables`` is the ordered sequence of joint symbols (``robot.q``).
    """
    indices = {}
    for number, q in enumerate(joint_variables, start=1):
        match = re.search(r"(\d+)$", q.name)
        if match and int(match.group(1)) == number:
            indices[q] = match.group(1)
    return indices


def _clashes(name: str, indices: set[str]) -> bool:
    match = _ABBREVIATION.fullmatch(name)
    return bool(match) and bool(indices) and all(digit in indices for digit in match.group(2))


def _strings(value: Any, path: tuple):
    if isinstance(value, str):
        yield path, value
    elif isinstance(value, dict):
        for key, inner in value.items():
            yield path + (key,), str(key)
            yield from _strings(inner, path + (key,))
    elif isinstance(value, list):
        for index, inner in enumerate(value):
            yield from _strings(inner, path + (index,))


def check_abbreviation_clash(r: FieldReader, robot) -> None:
    """Refuse a parameter whose name reads as an abbreviation (``c2`` beside cos θ₂) of a
    revolute joint of ``robot`` (a prismatic joint's variable is never under a cosine)."""
    revolute = {link.q for link in robot.links if link.joint == "revolute"}
    joints = {q: i for q, i in joint_indices(robot.q).items() if q in revolute}
    indices = set(joints.values())
    names = {q.name for q in joints}
    for top in ("robot", "values"):
        if not r.has((top,)):
            continue
        for path, text in _strings(r.get((top,)), (top,)):
            for name in _NAME.findall(text):
                if name in names or not _clashes(name, indices):
                    continue
                letter, digits = _ABBREVIATION.fullmatch(name).groups()
                meaning = "cos" if letter == "c" else "sin"
                variables = " + ".join(q.name for q, i in joints.items() if i in digits)
                printed = letter + digits.translate(_SUBSCRIPTS)
                raise r.error(path, f"the parameter {name} would print as {printed}, "
                                    f"which the documents use for {meaning}({variables})",
                              hint=f"rename it, e.g. {letter.upper()}{digits} or {letter}_len{digits}")
