"""What is wrong with an answer, as data.

In: a parsed answer and its key value (sympy), a sampler that evaluates both at random
points (see :class:`robodyn.solvers.checking.sampler.Sampler`) and the answer key. Out: a
list of :class:`Diagnosis` records (``Diagnosis("missing_term", terms=(m1*d1_ddot,))``);
their sentences (Spanish or English, terms in textbook notation) are
:mod:`robodyn.templates.feedback_text`'s.

Mistakes recognised, most specific first: the whole sign, a constant factor (2, 1/2...),
sine and cosine swapped, one symbol written for another (l_3 for L_3), a known wrong tensor
(at the centre of mass, in another frame, R^T I R, no or negative Steiner term); otherwise
the difference is expanded into terms grouped by their motion factors (c_2 θ̈_2, d̈_1...) and
each term is named: missing, extra, wrong sign, wrong factor or wrong coefficient.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from fractions import Fraction
from typing import Any, Mapping, Sequence

import numpy as np
import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.trig import reduce_sin_squares

__all__ = ["Diagnosis", "WrittenUnit", "diagnose", "term_diagnoses", "diagnose_matrix", "diagnose_numbers",
           "entries_only", "parse_diagnosis", "shape_diagnosis"]

# More wrong terms than this are summarised ("and 5 more terms") rather than listed.
_MAX_TERMS = 4


@dataclass(frozen=True)
class Diagnosis:
    """One finding. ``kind`` selects the sentence; ``terms`` are sympy terms to show;
    ``entry`` is the 1-based entry of a vector or matrix (``data["result"]`` names it)."""

    kind: str
    terms: tuple = ()
    entry: tuple[int, ...] | None = None
    data: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "terms", tuple(self.terms))
        object.__setattr__(self, "data", dict(self.data))


# --------------------------------------------------------------------------- reading and shape

def parse_diagnosis(error: ExpressionError) -> Diagnosis:
    """Why an answer could not be read, pointing at the character."""
    position = error.position
    excerpt = ""
    if position is not None and error.text:
        start = max(0, position - 10)
        excerpt = error.text[start: position + 10]
    return Diagnosis("parse_error", data={
        "message": error.message, "position": (position + 1) if position is not None else "?",
        "excerpt": excerpt})


def _shape_text(value: Any) -> str:
    if isinstance(value, sp.MatrixBase):
        return f"{value.rows}×{value.cols}"
    return "1×1"


def shape_diagnosis(answer: Any, expected: Any) -> Diagnosis:
    return Diagnosis("shape", data={"expected": _shape_text(expected), "got": _shape_text(answer)})


# --------------------------------------------------------------------------- scalar diagnoses

def _kinds(key) -> dict[sp.Symbol, str]:
    kinds = {}
    qdd = {sp.Symbol(f"{q.name}_ddot", **q.assumptions0) for q in key.q}
    for symbol in key.symbols.values():
        if symbol in qdd:
            kinds[symbol] = "qdd"
        elif symbol in key.qd:
            kinds[symbol] = "qd"
        elif symbol in key.q:
            kinds[symbol] = "q"
        else:
            kinds[symbol] = "positive" if symbol.is_positive else "real"
    return kinds


def _motion(key) -> set[sp.Symbol]:
    return {s for s, kind in _kinds(key).items() if kind in ("q", "qd", "qdd")}


def diagnose(answer: sp.Expr, expected: sp.Expr, sampler, key) -> list[Diagnosis]:
    """Name the mistake of a wrong scalar answer (most specific diagnosis first)."""
    if answer == 0 or expected == 0:  # nothing to compare a sign, factor or symbol with
        return term_diagnoses(answer, expected, _motion(key))
    a, a_mag = sampler.evaluate(answer)
    k, k_mag = sampler.evaluate(expected, cache=True)
    if sampler.close(a, a_mag, -k, k_mag):
        return [Diagnosis("sign")]
    factor = _constant_factor(a, k, k_mag)
    if factor is not None:
        return [Diagnosis("factor", data={"factor": factor})]
    for argument in _trig_arguments(expected):
        swap = {sp.sin(argument): sp.cos(argument), sp.cos(argument): sp.sin(argument)}
        if sampler.same(answer, expected.xreplace(swap)):
            return [Diagnosis("sin_cos_swapped", data={"argument": argument})]
    swapped = _swapped_symbols(answer, expected, sampler, key)
    if swapped:
        return [swapped]
    return term_diagnoses(answer, expected, _motion(key))


def _constant_factor(a: np.ndarray, k: np.ndarray, k_mag: np.ndarray) -> sp.Rational | None:
    """The small rational r with answer = r · key at every point, if there is one."""
    with np.errstate(all="ignore"):
        usable = np.isfinite(k) & (np.abs(k) > 1e-9 * np.maximum(k_mag, 1e-300))
        if usable.sum() < 2:
            return None
        ratio = a[usable] / k[usable]
        first = ratio[0]
        if not np.all(np.abs(ratio - first) <= 1e-8 * max(abs(first), 1e-300)) \
                or not np.isfinite(first) or abs(first.imag) > 1e-9:
            return None
    value = first.real
    if value == 0 or abs(value - 1) < 1e-9:
        return None
    fraction = Fraction(value).limit_denominator(12)
    if abs(float(fraction) - value) > 1e-9 * abs(value) or fraction == 1:
        return None
    return sp.Rational(fraction.numerator, fraction.denominator)


def _trig_arguments(expr: sp.Expr) -> list[sp.Expr]:
    return sorted({f.args[0] for f in expr.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)


def _swapped_symbols(answer, expected, sampler, key) -> Diagnosis | None:
    """One symbol written for another of the same kind (l3 for L3), or two exchanged."""
    kinds = _kinds(key)
    used = sorted(expected.free_symbols, key=lambda s: s.name)
    a, a_mag = sampler.evaluate(answer)
    # a symbol written for another shows up in the answer
    candidates = sorted(answer.free_symbols & set(kinds), key=lambda s: s.name)
    for right in used:
        for wrong in candidates:
            if wrong == right or kinds.get(wrong) != kinds.get(right):
                continue
            points = sampler.points
            for mutual in ((False, True) if wrong in expected.free_symbols else (False,)):
                override = {right: points[wrong], wrong: points[right]} if mutual else {right: points[wrong]}
                k, k_mag = sampler.evaluate(expected, override)
                if sampler.close(a, a_mag, k, k_mag):
                    return Diagnosis("exchanged_symbols" if mutual else "swapped_symbols",
                                     data={"wrong": wrong, "right": right})
    return None


# --------------------------------------------------------------------------- terms

def _grouped(expr: sp.Expr, motion: set[sp.Symbol]) -> dict[sp.Expr, sp.Expr]:
    """Expanded terms grouped by their motion factor: {c_2 θ̈_2: m_3 L_3 + m_3 l_3, ...}."""
    groups: dict[sp.Expr, sp.Expr] = {}
    for term in sp.Add.make_args(sp.expand(expr)):
        if term == 0:
            continue
        constant, moving = [], []
        for factor in sp.Mul.make_args(term):
            (moving if factor.free_symbols & motion else constant).append(factor)
        part = sp.Mul(*moving)
        groups[part] = groups.get(part, 0) + sp.Mul(*constant)
    return groups


def term_diagnoses(answer: sp.Expr, expected: sp.Expr, motion: set[sp.Symbol]) -> list[Diagnosis]:
    """The difference with the key, term by term (the shorter of plain and trig-reduced)."""
    plain = _compare_terms(answer, expected, motion)
    if len(plain) > 1 and (answer.has(sp.sin) or expected.has(sp.sin)):
        reduced = _compare_terms(reduce_sin_squares(answer), reduce_sin_squares(expected), motion)
        if reduced and len(reduced) < len(plain):
            plain = reduced
    if len(plain) > _MAX_TERMS:
        return plain[:_MAX_TERMS] + [Diagnosis("more_terms", data={"count": len(plain) - _MAX_TERMS})]
    return plain or [Diagnosis("no_detail")]


def _compare_terms(answer: sp.Expr, expected: sp.Expr, motion: set[sp.Symbol]) -> list[Diagnosis]:
    wanted, written = _grouped(expected, motion), _grouped(answer, motion)
    found: list[Diagnosis] = []
    for part in list(wanted) + [p for p in written if p not in wanted]:
        k = sp.expand(wanted.get(part, 0))
        a = sp.expand(written.get(part, 0))
        if sp.expand(a - k) == 0:
            continue
        if a == 0:
            found.append(Diagnosis("missing_term", terms=(sp.factor(k) * part,)))
        elif k == 0:
            found.append(Diagnosis("extra_term", terms=(sp.factor(a) * part,)))
        elif sp.expand(a + k) == 0:
            found.append(Diagnosis("term_sign", terms=(sp.factor(k) * part,)))
        else:
            ratio = sp.cancel(a / k)
            if ratio.is_Number:
                found.append(Diagnosis("term_factor", terms=(sp.factor(k) * part,), data={"factor": ratio}))
            else:
                found += _compare_coefficients(a, k, part)
    return found


def _compare_coefficients(a: sp.Expr, k: sp.Expr, part: sp.Expr) -> list[Diagnosis]:
    """Inside one motion group: which constant monomials are missing, extra or wrong."""
    wanted, written = k.as_coefficients_dict(), a.as_coefficients_dict()
    found = []
    for monomial in list(wanted) + [m for m in written if m not in wanted]:
        kc, ac = wanted.get(monomial, 0), written.get(monomial, 0)
        if kc == ac:
            continue
        term = monomial * part
        if ac == 0:
            found.append(Diagnosis("missing_term", terms=(kc * term,)))
        elif kc == 0:
            found.append(Diagnosis("extra_term", terms=(ac * term,)))
        elif ac == -kc:
            found.append(Diagnosis("term_sign", terms=(kc * term,)))
        else:
            found.append(Diagnosis("coefficient", terms=(term,), data={"expected": kc, "got": ac}))
    return found


# --------------------------------------------------------------------------- matrices and numbers

def _entry(index: int, shape: tuple[int, int]) -> tuple[int, ...]:
    i, j = divmod(index, shape[1])
    return (i + 1,) if shape[1] == 1 else (i + 1, j + 1)


def entries_only(expected: sp.MatrixBase, right: Sequence[bool], base: str) -> list[Diagnosis]:
    """Just which entries are wrong (when there is no time to say more)."""
    return [Diagnosis("wrong_entry", entry=_entry(n, expected.shape), data={"result": base})
            for n, ok in enumerate(right) if not ok]


def diagnose_matrix(answer: sp.MatrixBase, expected: sp.MatrixBase, right: Sequence[bool], sampler,
                    key, variants: Sequence[tuple], base: str) -> list[Diagnosis]:
    """A known wrong matrix as a whole, else each wrong entry named with its mistake."""
    def equal(x, y):
        return all(sampler.same(p, q) for p, q in zip(x, y))

    for kind, data, matrix in variants:
        if equal(answer, matrix) and not equal(matrix, expected):
            return [Diagnosis(kind, data=data)]
    if expected.rows == expected.cols and expected.rows > 1 and equal(answer.T, expected):
        return [Diagnosis("transposed")]
    if not any(right) and equal(-answer, expected):
        return [Diagnosis("sign")]
    found = []
    for n, ok in enumerate(right):
        if ok:
            continue
        entry = _entry(n, expected.shape)
        for diagnosis in diagnose(answer[n], expected[n], sampler, key):
            found.append(replace(diagnosis, entry=entry, data={**diagnosis.data, "result": base}))
    return found


@dataclass(frozen=True)
class WrittenUnit:
    """A numeric answer's numbers as written (before its unit is converted), the unit written
    and the key's unit for that quantity."""

    numbers: tuple[complex, ...]
    unit: str
    key_unit: str


def _close(a: complex, k: complex, tolerance: float) -> bool:
    return abs(a - k) <= tolerance * abs(k)


def diagnose_numbers(values: Sequence[complex], wanted: Sequence[complex], right: Sequence[bool],
                     target, tolerance: float = 1e-3, written: WrittenUnit | None = None) -> list[Diagnosis]:
    """Wrong numbers: only the unit (the numbers as written are the key's in the key's unit),
    the sign, exactly a power of ten (units?), or just the value expected; "exactly" is
    within ``tolerance``, relative."""
    if written is not None and all(_close(a, k, tolerance) for a, k in zip(written.numbers, wanted)):
        first = next(n for n, ok in enumerate(right) if not ok)
        return [Diagnosis("unit_off", data={"got": written.numbers[first].real, "unit": written.unit,
                                            "expected": wanted[first].real, "key_unit": written.key_unit})]
    found = []
    many = len(wanted) > 1
    shape = target.value.shape if many else (1, 1)
    for n, (a, k, ok) in enumerate(zip(values, wanted, right)):
        if ok:
            continue
        extra = {"result": target.base} if many else {}
        entry = _entry(n, shape) if many else None
        with np.errstate(all="ignore"):
            ratio = (a / k).real if k != 0 and a != 0 else 0.0
        if ratio and np.isfinite(ratio):
            exponent = round(np.log10(abs(ratio)))
            if abs(ratio + 1) <= tolerance:
                found.append(Diagnosis("sign", entry=entry, data=extra))
                continue
            if exponent and ratio > 0 and abs(ratio / 10.0 ** exponent - 1) <= tolerance:
                found.append(Diagnosis("power_of_ten", entry=entry, data={**extra, "exponent": exponent}))
                continue
        found.append(Diagnosis("numeric_value", entry=entry,
                               data={**extra, "expected": k.real, "got": a.real}))
    return found
