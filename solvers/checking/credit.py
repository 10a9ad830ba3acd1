"""Partial credit that measures the work: which entries count, and credit term by term.

In: a wrong answer and its key value (sympy), which entries the sampler found right, the
exercise's ``partial`` mode and a time budget. Out: the fraction of the points earned, a
number in [0, 1) (pure computation: the sentences are :mod:`robodyn.templates.feedback_text`'s).

- **Considered entries.** A vector or matrix is scored over the entries that carry work: the
  key's entries that are not exactly 0, and the key's zero entries where the answer wrote
  something that is not ≈ 0 (each such entry counts as wrong). Zeros rightly left zero
  count for nothing, so a tensor whose three diagonal entries are all wrong scores 0.
- **Term credit.** Key and answer are brought to one canonical form (:func:`terms_of`) and
  matched monomial by monomial: an answer term is right when the key has the same monomial
  with the same rational coefficient, every other answer term is extra, and the credit is
  ``max(0, right − ½·extra) / key terms``: a wrong coefficient is one term missing and one
  extra. An expression of more than :data:`MAX_TERMS` terms on either side, or one whose
  canonical form takes longer than the budget, earns no term credit (never an error).
- **Modes** (an exercise's ``partial``): ``terms`` scores an expression by its terms and a
  matrix by its considered entries, each earning its term credit; ``entries`` a matrix by
  its considered entries, each all or nothing, an expression all or nothing; ``none``
  everything all or nothing.

>>> x, y, z = sp.symbols("x y z", positive=True)
>>> term_credit(x + y, x + y + z)          # one of three terms missing
0.6666666666666666
>>> term_credit(x + y + 2*z, x + y + z)    # a wrong coefficient: one missing, one extra
0.5
"""

from __future__ import annotations

from functools import lru_cache
from math import comb
from typing import Sequence

import sympy as sp

from robodyn.solvers.time_limit import time_limit

__all__ = ["MAX_TERMS", "MODES", "considered", "entry_fraction", "matrix_fraction",
           "scalar_fraction", "term_credit", "terms_of", "verdict_of"]

MODES = ("terms", "entries", "none")
MAX_TERMS = 400      # terms of one side's canonical form beyond which there is no term credit
EXTRA_PENALTY = sp.Rational(1, 2)   # what each extra (or wrongly weighted) answer term takes off


def verdict_of(fraction: float) -> str:
    """``partial`` for a fraction strictly between 0 and 1, else ``incorrect`` (a wrong answer)."""
    return "partial" if 0 < fraction < 1 else "incorrect"


# --------------------------------------------------------------------------- entries

def considered(expected: Sequence, right: Sequence[bool]) -> list[bool]:
    """Which entries count: the key's non-zero ones, and its zeros the answer filled in.

    ``right[n]`` is the sampler's agreement of entry n; for a zero of the key it is exactly
    "the answer is ≈ 0 there", so a zero left zero is the only entry that does not count."""
    return [not (_is_zero(k) and ok) for k, ok in zip(expected, right)]


def entry_fraction(expected: Sequence, right: Sequence[bool]) -> float:
    """Right considered entries / considered entries (1 when none is considered)."""
    counted = considered(expected, right)
    total = sum(counted)
    if not total:
        return 1.0
    return sum(ok for ok, counts in zip(right, counted) if counts) / total


def matrix_fraction(answer: Sequence, expected: Sequence, right: Sequence[bool], mode: str,
                    seconds: float) -> float:
    """The credit of a wrong vector or matrix under ``mode`` (see the module's docstring).

    Under ``terms`` each wrong considered entry earns its term credit; the entries share one
    budget of ``seconds``, and those it does not reach earn nothing."""
    _check_mode(mode)
    if mode == "none":
        return 0.0
    if mode == "entries":
        return entry_fraction(expected, right)
    counted = considered(expected, right)
    total = sum(counted)
    if not total:
        return 1.0
    earned = [1.0 if ok else 0.0 for ok, counts in zip(right, counted) if counts]
    wrong = [(a, k) for a, k, ok, counts in zip(answer, expected, right, counted) if counts and not ok]
    credits: list[float] = []
    with time_limit(seconds):
        for a, k in wrong:
            credits.append(term_credit(a, k))
    return (sum(earned) + sum(credits)) / total


def scalar_fraction(answer: sp.Expr, expected: sp.Expr, mode: str, seconds: float) -> float:
    """The credit of a wrong expression: its term credit under ``terms``, else 0."""
    _check_mode(mode)
    if mode != "terms":
        return 0.0
    found = 0.0
    with time_limit(seconds):
        found = term_credit(answer, expected)
    return found


def _check_mode(mode: str) -> None:
    if mode not in MODES:
        raise ValueError(f"unknown partial-credit mode {mode!r} (expected one of {', '.join(MODES)})")


def _is_zero(value) -> bool:
    """Exactly the number 0 (sympy's zero): a key entry that carries no work."""
    return isinstance(value, (int, sp.Basic)) and value == 0


# --------------------------------------------------------------------------- terms

def term_credit(answer: sp.Expr, expected: sp.Expr) -> float:
    """``max(0, right − ½·extra) / key terms`` of a wrong answer; 0 when it cannot be measured.

    Strictly below 1: an answer whose canonical form is the key's would be right, and if
    the sampler disagreed with that, nothing is measured (0). Over :data:`MAX_TERMS` terms
    on either side, 0."""
    try:
        wanted = _key_terms(expected)
        written = _terms(answer, MAX_TERMS)
    except Exception:  # noqa: BLE001 - an expression credit cannot measure earns none, never an error
        return 0.0
    if not wanted or written is None:
        return 0.0
    right = sum(1 for monomial, coefficient in written.items() if wanted.get(monomial) == coefficient)
    extra = len(written) - right
    if right == len(wanted) and not extra:
        return 0.0
    return float(max(0, right - EXTRA_PENALTY * extra) / len(wanted))


@lru_cache(maxsize=4096)
def _key_terms(expected: sp.Expr) -> dict | None:
    """The key's terms, once per key expression (a key value is graded for the whole class)."""
    return _terms(expected, MAX_TERMS)


def terms_of(expr: sp.Expr, cap: int = MAX_TERMS) -> dict | None:
    """{monomial: rational coefficient} of ``expr`` in canonical form, or None past ``cap`` terms.

    The canonical form, the same for key and answer: angle sums and multiples written with
    single angles (``expand_trig``), the product expanded, every cos(x)ⁿ with n ≥ 2 written as
    (1 − sin(x)²)^⌊n/2⌋ cos(x)^(n mod 2) and expanded again: a normal form modulo
    sin² + cos² = 1, so m l² (sin² θ + cos² θ) is the one term m l². A monomial is a product
    of powers of symbols, sines and cosines, and any other factor taken whole (1/(a + b),
    √h, exp(x), π)."""
    found = _terms(expr, cap)
    if found is None:
        return None
    return {sp.Mul(*(base ** exponent for base, exponent in monomial)): _QQ.to_sympy(coefficient)
            for monomial, coefficient in found.items()}


_QQ = sp.QQ


class _TooMany(Exception):
    """An expansion past the term cap (inside :func:`_terms` only)."""


def _terms(expr: sp.Expr, cap: int) -> dict | None:
    """:func:`terms_of` with each monomial as a frozenset of (base, exponent) pairs.

    The expansion is polynomial arithmetic over the rationals in a ring whose generators
    are the factors of ``expr`` (much faster than sympy's ``expand`` on a key of a few
    hundred terms); a power of a base is one generator per base and exponent step, and the
    monomial adds up each base's exponents, so 1/x · x² is x and x · √x is x^(3/2)."""
    expr = sp.expand_trig(expr)
    atoms: dict[sp.Basic, tuple[sp.Basic, sp.Rational]] = {}
    _atoms(expr, atoms)
    for atom in list(atoms):       # each angle gets both its sine and its cosine
        if isinstance(atom, (sp.sin, sp.cos)):
            for other in (sp.sin(atom.args[0]), sp.cos(atom.args[0])):
                atoms.setdefault(other, (other, sp.Integer(1)))
    gens = sorted(atoms, key=sp.default_sort_key)
    if not gens:
        return {frozenset(): _QQ.from_sympy(expr)} if expr != 0 else {}
    ring = sp.polys.rings.PolyRing(gens, _QQ)
    index = {atom: n for n, atom in enumerate(gens)}
    try:
        polynomial = _polynomial(expr, ring, index, 10 * cap)
    except _TooMany:
        return None
    found = dict(polynomial.terms())
    for atom in gens:
        if isinstance(atom, sp.cos):
            found = _fewer_cosines(found, index[atom], index[sp.sin(atom.args[0])])
    if len(found) > cap:
        return None
    terms: dict[frozenset, object] = {}
    for exponents, coefficient in found.items():
        powers: dict[sp.Basic, sp.Rational] = {}
        for n, e in enumerate(exponents):
            if e:
                base, step = atoms[gens[n]]
                powers[base] = powers.get(base, 0) + step * e
        monomial = frozenset((base, e) for base, e in powers.items() if e != 0)
        terms[monomial] = terms.get(monomial, _QQ.zero) + coefficient
    return {monomial: c for monomial, c in terms.items() if c}


def _atoms(expr: sp.Basic, atoms: dict) -> None:
    """The ring's generators of ``expr``: atom -> (base, exponent step)."""
    if expr.is_Rational:
        return
    if expr.is_Add or expr.is_Mul:
        for arg in expr.args:
            _atoms(arg, atoms)
        return
    if expr.is_Pow and expr.exp.is_Rational:
        exponent = expr.exp
        if exponent.is_Integer and exponent > 0:
            _atoms(expr.base, atoms)
            return
        step = sp.Rational(1 if exponent > 0 else -1, exponent.q)
        atoms.setdefault(expr.base ** step, (expr.base, step))
        return
    atoms.setdefault(expr, (expr, sp.Integer(1)))


def _polynomial(expr: sp.Basic, ring, index: dict, limit: int):
    """``expr`` as an element of ``ring``; _TooMany when a step grows past ``limit`` terms."""
    if expr.is_Rational:
        return ring(_QQ.from_sympy(expr))
    if expr.is_Add:
        total = ring.zero
        for arg in expr.args:
            total += _polynomial(arg, ring, index, limit)
        return total
    if expr.is_Mul:
        product = ring.one
        for arg in expr.args:
            product *= _polynomial(arg, ring, index, limit)
            if len(product) > limit:
                raise _TooMany
        return product
    if expr.is_Pow and expr.exp.is_Rational:
        exponent = expr.exp
        if exponent.is_Integer and exponent > 0:
            base = _polynomial(expr.base, ring, index, limit)
            n = int(exponent)
            if len(base) > 1 and comb(len(base) + n - 1, n) > limit:
                raise _TooMany
            return base ** n
        step = sp.Rational(1 if exponent > 0 else -1, exponent.q)
        return ring.gens[index[expr.base ** step]] ** abs(int(exponent.p))
    return ring.gens[index[expr]]


def _fewer_cosines(terms: dict, c: int, s: int) -> dict:
    """Each cos(x)ⁿ (n ≥ 2, exponent slot ``c``) written as (1 − sin(x)²)^⌊n/2⌋ cos(x)^(n mod 2)."""
    out: dict = {}
    for exponents, coefficient in terms.items():
        n = exponents[c]
        if n < 2:
            out[exponents] = out.get(exponents, _QQ.zero) + coefficient
            continue
        half = n // 2
        base = list(exponents)
        base[c] = n % 2
        for k in range(half + 1):
            reduced = list(base)
            reduced[s] += 2 * k
            key = tuple(reduced)
            out[key] = out.get(key, _QQ.zero) + coefficient * comb(half, k) * (-1) ** k
    return {exponents: value for exponents, value in out.items() if value}
