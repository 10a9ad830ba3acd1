"""Follow-through (error carried forward): a wrong result that is right for the student's own
earlier results.

An exercise's ``depends`` (the kind's default chain unless the file overrides it, see
:data:`~robodyn.solvers.exercise.model.FOLLOW_THROUGH_RELATIONS`) says which results are
computed from which. This module recomputes a result from the student's versions of the
results it depends on, with the formula of each relation:

- body: ``inertia_com`` = I_O − m S(c) (I_O the key's tensor about the shape's origin, S
  Steiner's term); ``center_of_mass_in.F`` = R (c − o_F); ``inertia.F`` = R I_C Rᵀ + m S(p_C^F);
- robot: M = ∂²K/∂q̇∂q̇; G = ∂U/∂q; L = K − U; C = Christoffel(M); Ṁ = Σ ∂M/∂qᵢ q̇ᵢ;
  τ = M q̈ + C q̇ + G.

The student's version of a result is the key's value (or, when the student did not answer
it, its own recomputation from their earlier results) with every entry and whole answer the
student gave laid over it. A relation is used only where it reproduces the key from the
key's own results (a G that also holds a tool wrench is not ∂U/∂q, so G does not follow
from U there). :func:`departure` names the earliest result of the chain where the student's
work leaves the key.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import sympy as sp

from robodyn.solvers.bodies.steiner import steiner_term
from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.checking.sampler import Sampler
from robodyn.solvers.checking.targets import Target, resolve
from robodyn.solvers.robots.matrix_form import christoffel_C, mass_matrix_rate

__all__ = ["StudentWork", "FollowThrough", "follow_through", "numeric_follow_through", "departure",
           "upstream"]


@dataclass
class StudentWork:
    """One student's answers to one exercise: what the recomputations start from.

    ``parsed`` holds every answer that could be read (item path -> sympy), ``wrong`` the
    answers read but not right and ``unusable`` those that could not be read or judged
    (item path -> the answer as written), ``lines`` their lines.
    """

    key: AnswerKey
    parsed: dict[str, Any] = field(default_factory=dict)
    wrong: dict[str, str] = field(default_factory=dict)
    unusable: dict[str, str] = field(default_factory=dict)
    lines: dict[str, int] = field(default_factory=dict)
    _values: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class FollowThrough:
    """An answer consistent with the student's own earlier answers ``consistent_with``."""

    consistent_with: tuple[tuple[str, str], ...]


def follow_through(work: StudentWork, target: Target, parsed: Any, sampler: Sampler) -> FollowThrough | None:
    """A FollowThrough when the wrong answer ``parsed`` to ``target`` equals the key
    recomputed from the student's earlier results; None otherwise (or when nothing the
    student answered earlier is wrong, or the relation does not reproduce the key)."""
    key = work.key
    if target.numeric or key.follow_through <= 0:
        return None
    earlier = [path for path in work.wrong if _family(path) in upstream(key, target.base)]
    if not earlier or not _holds(key, target.base, sampler):
        return None
    # a result the student did not answer is either recomputed from their earlier answers
    # (they carried the error through it) or the key's (they found it another way)
    for transitive in (True, False):
        recomputed = _recomputed(work, target.base, transitive=transitive)
        if recomputed is not None and _same(parsed, _entry(recomputed, target.entry), sampler):
            break
    else:
        return None
    earlier.sort(key=lambda path: (work.lines.get(path) or 0, path))
    return FollowThrough(tuple((path, work.wrong[path]) for path in earlier))


def numeric_follow_through(work: StudentWork, target: Target, text: str, settings) -> FollowThrough | None:
    """A FollowThrough when the wrong numbers of ``numeric.<path>`` are the student's own
    symbolic result for ``<path>`` (or what their earlier results give for it) evaluated
    with the exercise's values, within the numeric tolerance."""
    from robodyn.solvers.checking.numeric import judge_numeric
    from robodyn.solvers.expressions.units import unit_factor
    key = work.key
    symbolic = target.base[len("numeric."):]
    chain = {_family(symbolic), *upstream(key, symbolic)}
    earlier = [path for path in work.wrong if _family(path) in chain]
    if not target.numeric or key.follow_through <= 0 or not earlier or not key.values_si:
        return None
    scale = unit_factor(target.quantity, key.units) if target.quantity else 1
    for transitive in (True, False):
        value = _value(work, symbolic, transitive=transitive)
        if value is None:
            return None
        numbers = value.subs(key.values_si) / scale
        if numbers.free_symbols:
            continue
        own = Target(target.path, target.base, sp.N(_entry(numbers, target.entry), 15), target.entry,
                     True, target.quantity)
        if judge_numeric(key, own, text, settings)[0] == "correct":
            break
    else:
        return None
    earlier.sort(key=lambda path: (work.lines.get(path) or 0, path))
    return FollowThrough(tuple((path, work.wrong[path]) for path in earlier))


def departure(work: StudentWork, target: Target) -> str:
    """The item path where the student's work first leaves the key on the way to
    ``target``: their wrong answer to the most upstream result it depends on, else the item."""
    base = target.base[len("numeric."):] if target.numeric else target.base
    chain = upstream(work.key, base) + ([_family(base)] if target.numeric else [])
    order = {name: n for n, name in enumerate(chain)}
    earlier = [path for path in [*work.wrong, *work.unusable] if _family(path) in order]
    if not earlier:
        return target.path
    return min(earlier, key=lambda path: (order[_family(path)], work.lines.get(path) or 0, path))


def upstream(key: AnswerKey, base: str) -> list[str]:
    """The results ``base`` depends on, directly or not, most upstream first (result
    families: ``center_of_mass``, ``M``...; a frame's own results keep their frame)."""
    found: list[str] = []

    def visit(name: str) -> None:
        for dep in _dependencies(key, name):
            if dep not in found:
                visit(dep)
                found.append(dep)

    visit(base)
    return found


# --------------------------------------------------------------------------- internals

def _family(path: str) -> str:
    """``inertia.1.2.3`` -> ``inertia.1``; ``M.1.2`` -> ``M``; ``center_of_mass.3`` -> ``center_of_mass``."""
    parts = path.split(".")
    if parts[0] in _FRAMED and len(parts) > 1:
        return ".".join(parts[:2])
    return parts[0]


def _dependencies(key: AnswerKey, base: str) -> tuple[str, ...]:
    parts = base.split(".")
    deps = key.depends.get(parts[0], ())
    if parts[0] in _FRAMED:
        frame = parts[1] if len(parts) > 1 else None
        return tuple(f"{dep}.{frame}" if dep in _FRAMED else dep for dep in deps) if frame else ()
    return deps


def _key_value(key: AnswerKey, base: str) -> Any:
    found = resolve(key, base)
    return None if found is None else found.value


def _value(work: StudentWork, base: str, depth: int = 0, transitive: bool = True) -> Any:
    """The student's version of a whole result (None when the key has no such result);
    ``transitive``: an unanswered result is recomputed from the student's earlier ones."""
    if (base, transitive) in work._values:
        return work._values[(base, transitive)]
    start = _key_value(work.key, base)
    if start is None:
        return None
    if transitive and depth < 8 and not _answered(work, base) and _dependencies(work.key, base) \
            and _uses_wrong(work, base):
        recomputed = _recomputed(work, base, depth + 1)
        start = start if recomputed is None else recomputed
    value = _overlaid(work, base, start)
    work._values[(base, transitive)] = value
    return value


def _answered(work: StudentWork, base: str) -> bool:
    return any(path == base or path.startswith(base + ".") for path in work.parsed)


def _uses_wrong(work: StudentWork, base: str) -> bool:
    chain = set(upstream(work.key, base))
    return any(_family(path) in chain for path in work.wrong)


def _overlaid(work: StudentWork, base: str, start: Any) -> Any:
    """``start`` with the student's whole answer and entry answers to ``base`` laid over it."""
    value = start
    whole = work.parsed.get(base)
    if whole is not None:
        shaped = _shaped(whole, start)
        if shaped is not None:
            value = shaped
    if not isinstance(value, sp.MatrixBase):
        return value
    value = sp.Matrix(value)
    for path, parsed in work.parsed.items():
        if not path.startswith(base + ".") or isinstance(parsed, sp.MatrixBase):
            continue
        target = resolve(work.key, path)
        if target is None or target.base != base or target.entry is None:
            continue
        if len(target.entry) == 1:
            value[target.entry[0] - 1] = parsed
        else:
            value[target.entry[0] - 1, target.entry[1] - 1] = parsed
    return sp.ImmutableMatrix(value)


def _shaped(parsed: Any, like: Any) -> Any:
    if isinstance(like, sp.MatrixBase):
        if not isinstance(parsed, sp.MatrixBase):
            return None
        if parsed.shape == like.shape:
            return parsed
        return parsed.T if 1 in like.shape and parsed.shape == like.shape[::-1] else None
    if isinstance(parsed, sp.MatrixBase):
        return parsed[0, 0] if parsed.shape == (1, 1) else None
    return parsed


def _recomputed(work: StudentWork, base: str, depth: int = 0, transitive: bool = True) -> Any:
    """``base`` recomputed from the student's versions of what it depends on."""
    deps = _dependencies(work.key, base)
    values = {dep.split(".")[0]: _value(work, dep, depth, transitive) for dep in deps}
    return _compute(work.key, base, values)


def _compute(key: AnswerKey, base: str, values: Mapping[str, Any]) -> Any:
    parts = base.split(".")
    formula = _FORMULAS.get(parts[0])
    if formula is None:
        return None
    try:
        return formula(key, parts[1] if len(parts) > 1 else None, values)
    except (TypeError, ValueError, sp.ShapeError, KeyError, IndexError):
        return None   # a student's value of the wrong shape: no recomputation


_holding: dict[tuple[int, str], tuple[AnswerKey, bool]] = {}


def _holds(key: AnswerKey, base: str, sampler: Sampler) -> bool:
    """Whether the relation reproduces the key's ``base`` from the key's own results."""
    found = _holding.get((id(key), base))
    if found is None or found[0] is not key:
        values = {dep.split(".")[0]: _key_value(key, dep) for dep in _dependencies(key, base)}
        expected = _key_value(key, base)
        recomputed = _compute(key, base, values)
        good = recomputed is not None and expected is not None and _same(recomputed, expected, sampler)
        found = _holding[(id(key), base)] = (key, good)
    return found[1]


def _entry(value: Any, entry: tuple[int, ...] | None) -> Any:
    if entry is None:
        return value
    return value[entry[0] - 1] if len(entry) == 1 else value[entry[0] - 1, entry[1] - 1]


def _same(answer: Any, expected: Any, sampler: Sampler) -> bool:
    answer = _shaped(answer, expected)
    if answer is None:
        return False
    pairs = zip(answer, expected) if isinstance(expected, sp.MatrixBase) else [(answer, expected)]
    for a, k in pairs:   # not through the sampler's key cache: recomputations are per student
        if not sampler.close(*sampler.evaluate(a), *sampler.evaluate(k)):
            return False
    return True


# --------------------------------------------------------------------------- the relations

def _inertia_com(key: AnswerKey, frame, values) -> Any:
    """I_C = I_O − m S(c): the key's tensor about the origin, shifted by the student's c."""
    c_key, c = key.results["center_of_mass"], values["center_of_mass"]
    m = key.steiner_mass
    return sp.ImmutableMatrix(key.results["inertia_com"] + steiner_term(m, c_key) - steiner_term(m, c))


def _center_of_mass_in(key: AnswerKey, frame, values) -> Any:
    R, origin, p_com = key.frames[frame]
    return None if origin is None else sp.ImmutableMatrix(R * (values["center_of_mass"] - origin))


def _inertia(key: AnswerKey, frame, values) -> Any:
    R, origin, p_com = key.frames[frame]
    p = p_com if origin is None else R * (values["center_of_mass"] - origin)
    mass = key.steiner_mass
    if values.get("mass") is not None and mass is not None and mass == key.results.get("mass"):
        mass = values["mass"]   # the Steiner term uses the mass result, not a given symbol m
    return sp.ImmutableMatrix(R * values["inertia_com"] * R.T + steiner_term(mass, sp.ImmutableMatrix(p)))


def _mass_matrix(key: AnswerKey, frame, values) -> Any:
    K = values["kinetic_energy"]
    return sp.ImmutableMatrix(len(key.qd), len(key.qd), lambda i, j: sp.diff(K, key.qd[i], key.qd[j]))


def _gravity(key: AnswerKey, frame, values) -> Any:
    U = values["potential_energy"]
    return sp.ImmutableMatrix([sp.diff(U, q) for q in key.q])


def _coriolis(key: AnswerKey, frame, values) -> Any:
    return christoffel_C(values["M"], key.q, key.qd)


def _mdot(key: AnswerKey, frame, values) -> Any:
    return mass_matrix_rate(values["M"], key.q, key.qd)


def _torques(key: AnswerKey, frame, values) -> Any:
    """τ = M q̈ + C q̇ + G + J_eᵀ w + M_m q̈ + τ_f, the extra terms the key's own."""
    qd, qdd = sp.ImmutableMatrix(key.qd), sp.ImmutableMatrix(key.qdd)
    tau = values["M"] * qdd + values["C"] * qd + values["G"]
    extra = key.results
    if isinstance(extra.get("tool_wrench_torque"), sp.MatrixBase):
        tau += extra["tool_wrench_torque"]
    if isinstance(extra.get("M_motor"), sp.MatrixBase):
        tau += extra["M_motor"] * qdd
    if isinstance(extra.get("friction"), sp.MatrixBase):
        tau += extra["friction"]
    return sp.ImmutableMatrix(tau)


_FRAMED = frozenset({"inertia", "center_of_mass_in"})
_FORMULAS: dict[str, Callable[[AnswerKey, str | None, Mapping[str, Any]], Any]] = {
    "inertia_com": _inertia_com,
    "center_of_mass_in": _center_of_mass_in,
    "inertia": _inertia,
    "M": _mass_matrix,
    "G": _gravity,
    "lagrangian": lambda key, frame, values: values["kinetic_energy"] - values["potential_energy"],
    "C": _coriolis,
    "Mdot": _mdot,
    "tau": _torques,
}
