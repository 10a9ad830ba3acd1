"""Students' answers + solved exercises -> verdicts, scores and diagnoses.

In: :class:`~robodyn.solvers.checking.answers.StudentAnswers` records and the answer keys
(:class:`AnswerKey`, built once per exercise from its :class:`Solution`). Out:
:class:`StudentResult` records: per item a verdict (``correct``, ``partial``,
``incorrect``, ``invalid``), a score and :class:`~robodyn.solvers.checking.diagnosis.Diagnosis`
data saying what is wrong. :func:`check_batch` runs many answer files in parallel.

How an answer is judged:

1. it is read by robodyn's parser with the exercise's symbol table (never ``eval``);
2. it is evaluated with the key at random points of the valid domain (positive symbols in
   [0.5, 2.5], revolute joint angles over a full turn, other reals in [-2, 2]) and the two
   must agree to 1e-8 relative to the size of their terms; vectors and matrices entry by
   entry, the score being the fraction of right entries;
3. agreement is confirmed symbolically (``expand``, then ``simplify`` on a small budget);
   a difference that is numerically nil but symbolically not (a rounded constant) is
   accepted with a note;
4. ``numeric.<path>`` answers are numbers, with optional units, within 0.5 %.

Everything about one answer runs under a time limit (``signal.setitimer`` in the process
that checks it), so a pathological answer becomes ``invalid`` instead of hanging a batch.
"""

from __future__ import annotations

import os
import re
import zlib
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, Mapping, Sequence

import numpy as np
import sympy as sp

from robodyn.solvers.checking import diagnosis as fb
from robodyn.solvers.checking.answers import AnswerItem, FileError, StudentAnswers, answer_files, read_answers
from robodyn.solvers.errors import ExerciseError, ExpressionError
from robodyn.solvers.expressions.parser import parse_expression
from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.exercise.model import BodyProblem, Exercise, RobotProblem
from robodyn.templates.notation import joint_indices, latex
from robodyn.solvers.steps import Solution
from robodyn.solvers.time_limit import TimeLimitExceeded, time_limit
from robodyn.solvers.expressions.numbers import as_sympy
from robodyn.solvers.expressions.units import DIMENSIONS, parse_unit, unit_factor

__all__ = [
    "AnswerKey", "Target", "ItemResult", "StudentResult", "CheckReport", "Sampler",
    "Settings", "build_key", "load_keys", "key_files", "check_item", "check_student",
    "check_batch", "time_limit", "TimeLimitExceeded", "VERDICTS",
]

VERDICTS = ("correct", "partial", "incorrect", "invalid")
_CONTRACT_RESULTS = frozenset({"mass", "center_of_mass", "inertia_com", "inertia", "tau", "M", "C", "G",
                               "kinetic_energy", "potential_energy", "numeric"})
_QUANTITY_OF = {"mass": "mass", "center_of_mass": "length", "center_of_mass_in": "length",
                "inertia_com": "inertia", "inertia": "inertia"}


@dataclass(frozen=True)
class Settings:
    """Budgets of one answer (seconds) and tolerances."""

    answer_seconds: float = 2.0        # parse + judge; beyond it the answer is invalid
    diagnosis_seconds: float = 1.0     # naming the mistake; beyond it the verdict stands alone
    confirm_seconds: float = 0.3       # symbolic confirmation of a numeric agreement
    relative_tolerance: float = 1e-8
    numeric_tolerance: float = 0.005   # answers of numeric.<path> are rounded
    points: int = 6
    latex_answers: bool = False        # keep each answer in textbook LaTeX (feedback documents)


# --------------------------------------------------------------------------- keys

@dataclass(frozen=True)
class AnswerKey:
    """What checking needs from one solved exercise; plain data, so it pickles to workers.

    ``variants`` maps a whole path (``inertia.1``) to known wrong results, each a
    (diagnosis kind, data, matrix) triple: the tensor at the centre of mass, R^T I R...
    """

    id: str
    kind: str
    symbols: dict[str, sp.Symbol]
    results: dict[str, Any]
    numeric: dict[str, Any]
    points: dict[str, float]
    q: tuple[sp.Symbol, ...] = ()
    qd: tuple[sp.Symbol, ...] = ()
    revolute: frozenset = frozenset()
    units: dict[str, str] = field(default_factory=dict)
    variants: dict[str, tuple] = field(default_factory=dict)
    Mdot: Any = None

    def item_points(self, item: str) -> float:
        return float(self.points.get(item, 1))


def build_key(exercise: Exercise, solution: Solution) -> AnswerKey:
    """The answer key of a solved exercise."""
    symbols = dict(exercise.symbols)
    q: tuple = ()
    qd: tuple = ()
    revolute: frozenset = frozenset()
    units: dict[str, str] = {}
    results = _plain(solution.results)
    variants: dict[str, tuple] = {}
    mdot = None
    problem = exercise.problem
    if isinstance(problem, RobotProblem):
        links = problem.robot.links
        for link in links:
            symbols[link.qd.name] = link.qd
            symbols[link.qdd.name] = link.qdd
        q, qd = tuple(link.q for link in links), tuple(link.qd for link in links)
        revolute = frozenset(link.q for link in links if link.joint == "revolute")
        if isinstance(results.get("M"), sp.MatrixBase):
            M = results["M"]
            mdot = results.get("Mdot")
            if mdot is None:
                mdot = sp.ImmutableMatrix(sum((M.diff(qi) * vi for qi, vi in zip(q, qd)),
                                              sp.zeros(*M.shape)))
    elif isinstance(problem, BodyProblem):
        units = dict(problem.units)
        variants = _inertia_variants(problem, results)
    return AnswerKey(id=exercise.id, kind=exercise.kind, symbols=symbols, results=results,
                     numeric=_plain(solution.numeric), points=dict(exercise.points), q=q, qd=qd,
                     revolute=revolute, units=units, variants=variants, Mdot=mdot)


def _plain(mapping: Mapping) -> dict:
    """Nested mappings as dicts (a MappingProxy does not pickle)."""
    return {key: _plain(value) if isinstance(value, Mapping) else value
            for key, value in mapping.items()}


def _inertia_variants(problem: BodyProblem, results: dict) -> dict[str, tuple]:
    """Common wrong tensors for each inertia path: other frames, R^T I R, no Steiner..."""
    tensors = results.get("inertia") or {}
    centre = results.get("inertia_com")
    if centre is None:
        return {}
    coms = results.get("center_of_mass_in") or {}
    mass = problem.body.mass if problem.body.mass is not None else results.get("mass")
    variants: dict[str, tuple] = {}
    for frame in problem.frames:
        name = frame.name
        found: list[tuple] = [("com_tensor", {"frame": name}, centre)]
        found += [("wrong_frame", {"frame": name, "other": other}, tensor)
                  for other, tensor in tensors.items() if other != name]
        p = coms.get(name)
        if p is not None and mass is not None:
            steiner = mass * ((p.T * p)[0, 0] * sp.eye(3) - p * p.T)
            R = frame.R
            found += [("rotation_transposed", {"frame": name}, sp.ImmutableMatrix(R.T * centre * R + steiner)),
                      ("no_steiner", {"frame": name}, sp.ImmutableMatrix(R * centre * R.T)),
                      ("steiner_sign", {"frame": name}, sp.ImmutableMatrix(R * centre * R.T - steiner))]
        variants[f"inertia.{name}"] = tuple(found)
    if tensors:
        variants["inertia_com"] = tuple(("wrong_frame", {"frame": "C", "other": other}, tensor)
                                        for other, tensor in tensors.items())
    return variants


def key_files(paths: Iterable[str | Path]) -> list[Path]:
    """Exercise files named or found in folders (recursively); answer files are skipped."""
    from robodyn.solvers.exercise.loader import exercise_files
    return exercise_files(paths, recursive=True, hint="--key takes exercise files or folders of them")


def load_keys(paths: Iterable[str | Path]) -> dict[str, AnswerKey]:
    """Load and solve every exercise once; an unreadable key raises ExerciseError."""
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.solve import solve
    keys: dict[str, AnswerKey] = {}
    sources: dict[str, Path] = {}
    for path in key_files(paths):
        exercise = load_exercise(path)
        if exercise.id in keys:
            raise ExerciseError("id", f"the exercise id {exercise.id!r} is also used by "
                                      f"{sources[exercise.id]}", file=str(path),
                                hint="each key needs its own id")
        keys[exercise.id] = build_key(exercise, solve(exercise))
        sources[exercise.id] = path
    return keys


# --------------------------------------------------------------------------- targets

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


# --------------------------------------------------------------------------- sampling

class Sampler:
    """Evaluates expressions at a fixed set of random points of an exercise's domain.

    Values are numpy complex arrays (one entry per point), computed by walking the sympy
    tree, so nothing is compiled or executed; key values are cached.
    """

    def __init__(self, key: AnswerKey, count: int = 6, tolerance: float = 1e-8):
        rng = np.random.default_rng(zlib.crc32(key.id.encode()))
        names = set(key.symbols.values())
        for value in key.results.values():
            names |= _free_symbols(value)
        self.points: dict[sp.Symbol, np.ndarray] = {}
        for symbol in sorted(names, key=lambda s: s.name):
            if symbol in key.revolute:
                low, high = -np.pi, np.pi
            elif symbol.is_positive:
                low, high = 0.5, 2.5
            else:
                low, high = -2.0, 2.0
            self.points[symbol] = rng.uniform(low, high, count).astype(complex)
        self.count = count
        self.tolerance = tolerance
        self._cache: dict[sp.Basic, tuple[np.ndarray, np.ndarray]] = {}

    def evaluate(self, expr: sp.Basic, override: Mapping[sp.Symbol, np.ndarray] | None = None,
                 cache: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """(values, magnitudes) at the points; magnitude adds the terms' absolute values."""
        if cache and not override:
            found = self._cache.get(expr)
            if found is None:
                found = self._cache[expr] = self._walk(as_sympy(expr), self.points)
            return found
        points = {**self.points, **override} if override else self.points
        return self._walk(as_sympy(expr), points)

    def same(self, answer: sp.Basic, expected: sp.Basic,
             override: Mapping[sp.Symbol, np.ndarray] | None = None) -> bool:
        """True when ``answer`` equals ``expected`` at every point where the key is finite."""
        a, a_mag = self.evaluate(answer)
        k, k_mag = self.evaluate(expected, override, cache=override is None)
        return self.close(a, a_mag, k, k_mag)

    def close(self, a, a_mag, k, k_mag) -> bool:
        with np.errstate(all="ignore"):
            usable = np.isfinite(k)
            if usable.sum() < max(2, self.count // 2):
                return bool(np.all(np.isnan(a) == np.isnan(k)))
            scale = np.maximum(np.maximum(np.abs(k_mag), np.abs(a_mag)), 1e-300)
            error = np.abs(a - k)
            good = np.isfinite(a) & (error <= self.tolerance * scale)
        return bool(np.all(good[usable]))

    def _walk(self, e: sp.Basic, points) -> tuple[np.ndarray, np.ndarray]:
        with np.errstate(all="ignore"):
            return self._node(e, points)

    def _node(self, e: sp.Basic, points) -> tuple[np.ndarray, np.ndarray]:
        n = self.count
        if e.is_Symbol:
            value = points.get(e)
            if value is None:  # a symbol outside the table (only the key can have one)
                value = points.setdefault(e, np.random.default_rng(zlib.crc32(e.name.encode()))
                                          .uniform(-2.0, 2.0, n).astype(complex))
            return value, np.abs(value)
        if e.is_Number or e.is_NumberSymbol:
            try:
                # exact rationals straight from their integers: complex(e) goes through evalf
                number = complex(int(e.p) / int(e.q)) if e.is_Rational else complex(e)
            except (OverflowError, TypeError, ZeroDivisionError):
                number = complex(np.inf)
            value = np.full(n, number)
            return value, np.abs(value)
        if e.is_Add:
            value, mag = np.zeros(n, complex), np.zeros(n)
            for arg in e.args:
                v, m = self._node(arg, points)
                value, mag = value + v, mag + m
            return value, mag
        if e.is_Mul:
            value, mag = np.ones(n, complex), np.ones(n)
            for arg in e.args:
                v, m = self._node(arg, points)
                value, mag = value * v, mag * m
            return value, mag
        if e.is_Pow:
            base, base_mag = self._node(e.base, points)
            exponent, _ = self._node(e.exp, points)
            value = np.power(base, exponent)
            if e.exp.is_number and e.exp.is_real:
                return value, np.power(base_mag, float(e.exp))
            return value, np.abs(value)
        function = _NUMPY_FUNCTIONS.get(type(e))
        if function is not None:
            argument, _ = self._node(e.args[0], points)
            value = function(argument)
            return value, np.abs(value)
        # Anything else the key may hold (Abs, a Piecewise...): sympy evaluates it point by point.
        values = []
        for index in range(n):
            substitution = {s: sp.Float(points[s][index].real, 17) for s in e.free_symbols if s in points}
            try:
                values.append(complex(e.xreplace(substitution).evalf()))
            except (TypeError, ValueError):
                values.append(complex(np.nan))
        value = np.array(values, complex)
        return value, np.abs(value)


_NUMPY_FUNCTIONS = {sp.sin: np.sin, sp.cos: np.cos, sp.tan: np.tan, sp.exp: np.exp}


def _free_symbols(value: Any) -> set:
    if isinstance(value, dict):
        return set().union(*(_free_symbols(v) for v in value.values())) if value else set()
    return set(value.free_symbols) if isinstance(value, sp.Basic) else set()


# --------------------------------------------------------------------------- results

@dataclass(frozen=True)
class ItemResult:
    """One graded item; ``diagnoses`` say what is wrong, ``notes`` remark on a right answer."""

    exercise: str
    item: str
    answer: str
    verdict: str
    score: float
    max_score: float
    diagnoses: tuple[Diagnosis, ...] = ()
    notes: tuple[Diagnosis, ...] = ()
    answer_latex: str | None = None    # the parsed answer in textbook notation, when asked for
    line: int | None = None
    joints: tuple = ()


@dataclass(frozen=True)
class StudentResult:
    id: str
    name: str
    source: str
    items: tuple[ItemResult, ...]

    @property
    def score(self) -> float:
        return round(sum(item.score for item in self.items), 6)

    @property
    def max_score(self) -> float:
        return round(sum(item.max_score for item in self.items), 6)


@dataclass(frozen=True)
class CheckReport:
    students: tuple[StudentResult, ...]
    errors: tuple[FileError, ...]


# --------------------------------------------------------------------------- one item

_samplers: dict[int, tuple[AnswerKey, Sampler]] = {}


def _sampler(key: AnswerKey, settings: Settings) -> Sampler:
    """One sampler per key object (its key values cached across the answers it checks)."""
    found = _samplers.get(id(key))
    if found is None or found[0] is not key or found[1].count != settings.points \
            or found[1].tolerance != settings.relative_tolerance:
        found = _samplers[id(key)] = (key, Sampler(key, settings.points, settings.relative_tolerance))
    return found[1]


def check_item(key: AnswerKey | None, answer: AnswerItem, settings: Settings = Settings()) -> ItemResult:
    """Grade one answer against its key; never raises for anything the student wrote."""
    def result(verdict: str, fraction: float, diagnoses=(), notes=(), parsed=None, points=1.0):
        text = None
        if parsed is not None and settings.latex_answers:
            text = latex(parsed, joints=joint_indices(key.q))
        return ItemResult(answer.exercise, answer.item, answer.answer, verdict,
                          round(points * fraction, 6), points, tuple(diagnoses), tuple(notes),
                          text, answer.line, key.q if key else ())

    if key is None:
        return result("invalid", 0, [Diagnosis("unknown_exercise", data={"exercise": answer.exercise})],
                      points=0.0)
    target = resolve(key, answer.item)
    if target is None:
        known = known_items(key)
        return result("invalid", 0, [Diagnosis("unknown_item", data={
            "exercise": key.id, "item": answer.item, "known": ", ".join(known[:12])
            + (", ..." if len(known) > 12 else "")})], points=0.0)
    points = key.item_points(answer.item)
    if answer.problem:
        return result("invalid", 0, [Diagnosis("unreadable", data={"message": answer.problem})], points=points)
    if not answer.answer.strip():
        return result("invalid", 0, [Diagnosis("empty")], points=points)
    try:
        with time_limit(settings.answer_seconds) as limit:
            try:
                if target.numeric:  # shown as written, unit included
                    verdict, fraction, diagnoses, notes = _judge_numeric(key, target, answer.answer, settings)
                    parsed = None
                else:
                    parsed = parse_expression(answer.answer, key.symbols)
                    verdict, fraction, diagnoses, notes = _judge(key, target, parsed, settings)
            except ExpressionError as error:
                return result("invalid", 0, [fb.parse_diagnosis(error)], points=points)
    except TimeLimitExceeded:  # a timer that fired while a nested limit was being closed
        limit.expired = True
    if limit.expired:
        return result("invalid", 0, [Diagnosis("timeout", data={"seconds": settings.answer_seconds})],
                      points=points)
    return result(verdict, fraction, diagnoses, notes, parsed, points)


def _judge(key: AnswerKey, target: Target, parsed: sp.Basic, settings: Settings):
    """(verdict, fraction right, diagnoses, notes) of a parsed symbolic answer."""
    sampler = _sampler(key, settings)
    expected = target.value
    if isinstance(expected, sp.MatrixBase):
        answer = _as_shape(parsed, expected.shape)
        if answer is None:
            return "incorrect", 0.0, [fb.shape_diagnosis(parsed, expected)], []
        right = [sampler.same(a, k) for a, k in zip(answer, expected)]
        notes: list[Diagnosis] = []
        if all(right):
            notes = _confirm_all(answer, expected, sampler, settings)
            return "correct", 1.0, [], notes
        if target.path == "C" and key.Mdot is not None:
            verdict = _other_coriolis(key, answer, expected, sampler)
            if verdict is not None:
                return verdict
        fraction = sum(right) / len(right)
        verdict = "partial" if any(right) else "incorrect"
        with time_limit(settings.diagnosis_seconds) as limit:
            diagnoses = fb.diagnose_matrix(answer, expected, right, sampler, key,
                                           key.variants.get(target.base, ()), target.base)
        if limit.expired:
            diagnoses = fb.entries_only(expected, right, target.base)
        return verdict, fraction, diagnoses, []
    if isinstance(parsed, sp.MatrixBase):
        if parsed.shape != (1, 1):
            return "incorrect", 0.0, [fb.shape_diagnosis(parsed, expected)], []
        parsed = parsed[0, 0]
    if sampler.same(parsed, expected):
        return "correct", 1.0, [], _confirm_all([parsed], [expected], sampler, settings)
    with time_limit(settings.diagnosis_seconds) as limit:
        diagnoses = fb.diagnose(parsed, expected, sampler, key)
    if limit.expired:
        diagnoses = [Diagnosis("no_detail")]
    return "incorrect", 0.0, diagnoses, []


def _as_shape(parsed: sp.Basic, shape: tuple[int, int]) -> sp.MatrixBase | None:
    """The answer as a matrix of ``shape``; a row vector counts for a column one."""
    if not isinstance(parsed, sp.MatrixBase):
        return None
    if parsed.shape == shape:
        return parsed
    if 1 in shape and parsed.shape == shape[::-1]:
        return parsed.T
    return None


def _confirm_all(answers: Sequence, expected: Sequence, sampler: Sampler, settings: Settings) -> list[Diagnosis]:
    """Confirm a numeric agreement symbolically (expand, then simplify, on a small budget).

    A difference that neither removes and that is numerically above rounding noise is a
    rounded constant (``0.333333333`` for 1/3): accepted, with a note.
    """
    unconfirmed = []
    with time_limit(settings.confirm_seconds):
        for a, k in zip(answers, expected):
            difference = sp.expand(a - k)
            # cheap trig normal form first (sin^2 -> 1 - cos^2, double angles), simplify last
            if difference != 0 and fb.trig_normal(difference) != 0 and sp.simplify(difference) != 0:
                unconfirmed.append((a, k))
    for a, k in unconfirmed:
        value, _ = sampler.evaluate(a)
        wanted, magnitude = sampler.evaluate(k, cache=True)
        with np.errstate(all="ignore"):
            if np.nanmax(np.abs(value - wanted) / np.maximum(magnitude, 1e-300)) > 1e-12:
                return [Diagnosis("within_tolerance")]
    return []


def _other_coriolis(key: AnswerKey, answer: sp.MatrixBase, expected: sp.MatrixBase, sampler: Sampler):
    """A C that is not Christoffel's but gives the same C q̇: right if Ṁ − 2C stays skew."""
    qd = sp.ImmutableMatrix(key.qd)
    if not all(sampler.same(a, k) for a, k in zip(answer * qd, expected * qd)):
        return None
    N = key.Mdot - 2 * answer
    skew = all(sampler.same(N[i, j], -N[j, i]) for i in range(N.rows) for j in range(i, N.cols))
    if skew:
        return "correct", 1.0, [], [Diagnosis("not_christoffel")]
    right = [sampler.same(a, k) for a, k in zip(answer, expected)]
    verdict = "partial" if any(right) else "incorrect"
    return verdict, sum(right) / len(right), [Diagnosis("not_skew")], []


# --------------------------------------------------------------------------- numeric items

_UNIT_TAIL = re.compile(r"(?:^|(?<=[\s\d\])}]))((?:[A-Za-z]+(?:\s*(?:\^|\*\*)\s*-?\d+|[²³])?)"
                        r"(?:\s*[*/·.]?\s*[A-Za-z]+(?:\s*(?:\^|\*\*)\s*-?\d+|[²³])?)*)\s*$")


def split_unit(text: str) -> tuple[str, str]:
    """``"7.0686e6 g*mm^2"`` -> ``("7.0686e6", "g*mm^2")``; no unit -> ``(text, "")``."""
    match = _UNIT_TAIL.search(text.strip())
    if not match or not match.group(1):
        return text, ""
    candidate = re.sub(r"(?<=[A-Za-z0-9²³])\s+(?=[A-Za-z])", "*", match.group(1).strip())
    try:
        parse_unit(candidate)
    except ExpressionError:
        return text, ""
    return text.strip()[: match.start(1)].strip(), candidate


def _number(value: sp.Expr) -> complex:
    try:
        return complex(value)
    except (OverflowError, TypeError, ValueError):
        return complex(np.nan)


def _judge_numeric(key: AnswerKey, target: Target, text: str, settings: Settings):
    """Numbers (optionally with a unit) against ``numeric.<path>`` within the tolerance."""
    number_text, unit = split_unit(text)
    scale = sp.Integer(1)
    if unit:
        factor, dimension = parse_unit(unit)
        quantity = target.quantity
        if quantity is None:
            raise ExpressionError("no unit is expected in this answer", text, len(number_text))
        if dimension != DIMENSIONS[quantity]:
            raise ExpressionError(f"{unit!r} is not a unit of {quantity}", text, len(number_text) + 1)
        scale = factor / unit_factor(quantity, key.units)
    parsed = parse_expression(number_text, {})
    expected = target.value
    if isinstance(expected, sp.MatrixBase):
        answer = _as_shape(parsed, expected.shape)
        if answer is None:
            return "incorrect", 0.0, [fb.shape_diagnosis(parsed, expected)], []
        values = [_number(a * scale) for a in answer]
    else:
        if isinstance(parsed, sp.MatrixBase):
            return "incorrect", 0.0, [fb.shape_diagnosis(parsed, expected)], []
        values = [_number(parsed * scale)]
    wanted = [complex(k) for k in (expected if isinstance(expected, sp.MatrixBase) else [expected])]
    largest = max((abs(k) for k in wanted), default=0.0)
    right = [abs(a - k) <= settings.numeric_tolerance * max(abs(k), 1e-6 * largest)
             for a, k in zip(values, wanted)]
    fraction = sum(right) / len(right)
    if all(right):
        return "correct", 1.0, [], []
    verdict = "partial" if any(right) else "incorrect"
    return verdict, fraction, fb.diagnose_numbers(values, wanted, right, target), []


# --------------------------------------------------------------------------- students and batches

def check_student(student: StudentAnswers, keys: Mapping[str, AnswerKey],
                  settings: Settings = Settings()) -> tuple[StudentResult, list[FileError]]:
    """Grade every answer of a student; unknown exercises and items are also file errors."""
    items = []
    errors = []
    for answer in student.items:
        result = check_item(keys.get(answer.exercise), answer, settings)
        items.append(result)
        if result.diagnoses and result.diagnoses[0].kind in ("unknown_exercise", "unknown_item"):
            what = (f"unknown exercise {answer.exercise!r}" if result.diagnoses[0].kind == "unknown_exercise"
                    else f"exercise {answer.exercise} has no result {answer.item!r}")
            errors.append(FileError(student.source, answer.line, what))
    return StudentResult(student.id, student.name, student.source, tuple(items)), errors


_worker_keys: Mapping[str, AnswerKey] = {}
_worker_settings = Settings()


def _init_worker(keys: Mapping[str, AnswerKey], settings: Settings) -> None:
    global _worker_keys, _worker_settings
    _worker_keys, _worker_settings = keys, settings


def _run_task(task: Path | StudentAnswers) -> tuple[list[StudentResult], list[FileError]]:
    """One unit of work: an answer file to read and grade, or one student already read."""
    if isinstance(task, StudentAnswers):
        students, errors = [task], []
    else:
        students, errors = read_answers(task)
    results = []
    for student in students:
        result, item_errors = check_student(student, _worker_keys, _worker_settings)
        results.append(result)
        errors += item_errors
    return results, errors


def check_batch(paths: Iterable[str | Path], keys: Mapping[str, AnswerKey], *, jobs: int | None = None,
                settings: Settings = Settings(),
                progress: Callable[[int, int], None] | None = None) -> CheckReport:
    """Grade answer files (or folders of them) against ``keys``, ``jobs`` processes at once.

    YAML files are read by the workers; class CSV files are read here and split by student
    so one big class still spreads over the workers. Results keep the order of the files.
    ``progress(done, total)`` is called as tasks finish.
    """
    files = answer_files(paths)
    tasks: list[Path | StudentAnswers] = []
    errors: list[FileError] = []
    for file in files:
        if file.suffix.lower() == ".csv":
            students, file_errors = read_answers(file)
            tasks += students
            errors += file_errors
        else:
            tasks.append(file)
    jobs = max(1, jobs or os.cpu_count() or 1)
    outcomes: list[tuple[list[StudentResult], list[FileError]]] = []
    if jobs == 1 or len(tasks) < 2:
        _init_worker(keys, settings)
        for done, task in enumerate(tasks, start=1):
            outcomes.append(_run_task(task))
            if progress:
                progress(done, len(tasks))
    else:
        with ProcessPoolExecutor(max_workers=min(jobs, len(tasks)), initializer=_init_worker,
                                 initargs=(dict(keys), settings)) as pool:
            chunk = max(1, min(16, len(tasks) // (4 * jobs)))
            for done, outcome in enumerate(pool.map(_run_task, tasks, chunksize=chunk), start=1):
                outcomes.append(outcome)
                if progress:
                    progress(done, len(tasks))
    students: list[StudentResult] = []
    for results, task_errors in outcomes:
        students += results
        errors += task_errors
    return CheckReport(tuple(students), tuple(errors))
