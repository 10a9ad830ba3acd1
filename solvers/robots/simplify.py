"""Simplification into the form a teacher writes, and exact zero tests for trig polynomials.

In: sympy expressions polynomial in joint velocities/accelerations whose coefficients are
polynomials in sin/cos of the joint angles (what kinematics and dynamics produce).
Out:

- :func:`readable` collects an expression by q̈_j and q̇_j q̇_k (then the rest), combines
  ``c2 c3 - s2 s3`` into ``cos(theta2 + theta3)``, removes ``s² + c²`` where that shortens
  the result, and factors each coefficient by "mass-like" symbols so shared factors such
  as ``m3 (L3 + l3)`` stay visible -- never one giant expanded sum;
- :func:`vanishes` decides exactly whether a trig polynomial is zero: the general test of
  :mod:`robodyn.solvers.expressions.trig`, re-exported (the solver's cross-check and
  skew-symmetry proof use the faster ring test of :mod:`~robodyn.solvers.robots.trig_zero`,
  which falls back to it).

Only ``expand``, ``collect``, hashed pair merges (angle sums, s² + c² = 1) and ``factor``
on small coefficients are used (no ``simplify`` on big expressions), and coefficient
simplification is cached. Each gives exactly sympy's answer, faster: ``expand`` runs in
sparse polynomial arithmetic and is collected by joint rates as it is read
(:mod:`~robodyn.solvers.robots.expansion`), ``factor_terms`` caches its sub-results and
runs ``gcd_terms`` on dictionaries, the pair merges of a trig monomial are worked out once,
and ``factor``'s answer is found by gcds where a generator has degree 1
(:mod:`~robodyn.solvers.robots.factoring`).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Iterable, Sequence

import sympy as sp
from sympy.core.exprtools import gcd_terms
from sympy.core.mul import _keep_coeff

from robodyn.solvers.expressions.numbers import as_sympy
from robodyn.solvers.expressions.trig import vanishes  # the one exact zero test, re-exported
from robodyn.solvers.robots.expansion import expand_collected, expand_polynomial, is_expanded
from robodyn.solvers.robots.factoring import common_terms, factorization

__all__ = ["readable", "readable_matrix", "simplify_trig", "combine_trig", "vanishes",
           "matrices_equal"]


def _trig_atoms(expr: sp.Expr) -> set[sp.Basic]:
    return {a for a in expr.atoms(sp.sin, sp.cos)}


def _product(factors: list[sp.Expr]) -> sp.Expr:
    """``sympy.Mul(*factors)`` for factors taken in order from one expanded product (no
    sums among them): they are already in ``Mul``'s canonical order and combined, so the
    product is built without flattening and sorting it again."""
    if not factors:
        return sp.S.One
    if len(factors) == 1:
        return factors[0]
    if any(f.is_Add for f in factors):
        return sp.Mul(*factors)
    return sp.Mul._from_args(factors, True)


@lru_cache(maxsize=16384)
def _has_trig(factor: sp.Expr) -> bool:
    return factor.has(sp.sin, sp.cos)


@lru_cache(maxsize=16384)
def _role(factor: sp.Expr, grouping: frozenset) -> int:
    """0 for a mass-like factor (its symbols all in ``grouping``), 1 for a trig one, 2 else."""
    symbols = factor.free_symbols
    if symbols and symbols <= grouping:
        return 0
    return 1 if _has_trig(factor) else 2


class _TrigSum:
    """An expanded sum as {(symbolic factor, trig monomial): rational number}.

    Angle-sum identities and s² + c² = 1 are applied as pair merges between entries with
    the same symbolic factor, found by hashing: each merge removes a term, so this is fast
    and never lengthens the sum (sympy's ``TR10i`` searches pairs with heavy machinery).
    """

    def __init__(self, expr: sp.Expr):
        self.expr = expr
        self.terms: dict[tuple[sp.Expr, sp.Expr], sp.Expr] = {}
        self.written: dict[tuple[sp.Expr, sp.Expr], sp.Expr] = {}   # key -> the term as given
        for term in sp.Add.make_args(expr):
            number, rest = term.as_coeff_Mul()
            trig, symbolic = [], []
            for factor in sp.Mul.make_args(rest):
                (trig if _has_trig(factor) else symbolic).append(factor)
            key = (_product(symbolic), _product(trig))
            self.written[key] = None if key in self.terms else term
            self._add(key, number)
        self.merged = False

    def _add(self, key, number) -> None:
        total = self.terms.get(key, 0) + number
        if total == 0:
            self.terms.pop(key, None)
        else:
            self.terms[key] = total

    def _merge(self, key, partner, new_key, number) -> None:
        del self.terms[key]
        del self.terms[partner]
        self._add(new_key, number)
        self.queue.append(new_key)
        self.merged = True

    def _try(self, key) -> bool:
        number = self.terms.get(key)
        if number is None:
            return False
        symbolic, trig = key
        for partner, ratio, merged, sign in _merges(trig):
            if self.terms.get((symbolic, partner)) == ratio * number:
                self._merge(key, (symbolic, partner), (symbolic, merged), sign * number)
                return True
        return False

    def combined(self) -> sp.Expr:
        self.queue = list(self.terms)
        while self.queue:
            self._try(self.queue.pop())
        if not self.merged:
            return self.expr   # the same terms: the same sum
        return sp.Add(*[self._term(key, number) for key, number in self.terms.items()])

    def _term(self, key, number) -> sp.Expr:
        written = self.written.get(key)
        if written is not None and written.as_coeff_Mul()[0] == number:
            return written   # untouched by the merges: no need to multiply it out again
        symbolic, trig = key
        return number * symbolic * trig


@lru_cache(maxsize=16384)
def _merges(trig: sp.Expr) -> tuple:
    """The pair merges a term with trig monomial ``trig`` may take part in, in the order
    they are tried: (partner's trig monomial, partner's number / this number, the merged
    term's trig monomial, its number / this number). A pure function of ``trig``, so it is
    worked out once per monomial, not once per term and pass."""
    powers = trig.as_powers_dict()
    factors = [f for f in powers if isinstance(f, (sp.sin, sp.cos))]
    found = []
    # Angle sums: cos a cos b -+ sin a sin b, sin a cos b +- cos a sin b.
    for f in factors:
        for g in factors:
            if f is g or f.args[0] == g.args[0]:
                continue
            a, b = f.args[0], g.args[0]
            base = trig / (f * g)
            if isinstance(f, sp.cos) and isinstance(g, sp.cos):
                if sp.default_sort_key(f) > sp.default_sort_key(g):
                    continue
                partner = base * sp.sin(a) * sp.sin(b)
                found += [(partner, -1, base * sp.cos(a + b), 1), (partner, 1, base * sp.cos(a - b), 1)]
            elif isinstance(f, sp.sin) and isinstance(g, sp.cos):
                partner = base * sp.cos(a) * sp.sin(b)
                found += [(partner, 1, base * sp.sin(a + b), 1), (partner, -1, base * sp.sin(a - b), 1)]
    # Pythagoras: k s² R + k c² R = k R and k s² R - k R = -k c² R (and with s, c swapped).
    for f in factors:
        if powers[f] < 2:
            continue
        x = f.args[0]
        g = sp.cos(x) if isinstance(f, sp.sin) else sp.sin(x)
        base = trig / f ** 2
        found += [(base * g ** 2, 1, base, 1), (base, -1, base * g ** 2, -1)]
    return tuple(found)


def combine_trig(expr: sp.Expr) -> sp.Expr:
    """Angle sums combined and s² + c² removed in an expanded trig polynomial.

    >>> t2, t3 = sp.symbols('theta2 theta3', real=True)
    >>> combine_trig(sp.cos(t2)*sp.cos(t3) - sp.sin(t2)*sp.sin(t3) + sp.sin(t2)**2 + sp.cos(t2)**2)
    cos(theta2 + theta3) + 1
    """
    expr = expand_polynomial(expr)
    if expr.has(sp.Float):
        # Float coefficients never match exactly: the pair search would only cost time.
        return expr
    return _TrigSum(expr).combined()


def _degree(term: sp.Expr) -> int:
    return sum(int(e) for b, e in term.as_powers_dict().items() if not b.is_number)


@lru_cache(maxsize=8192)
def _factor_inner(poly: sp.Expr) -> sp.Expr:
    """Factor a small polynomial if that gives a shorter product (``L3² + 2 L3 l3 + l3²``).

    Sums of degree-1 terms are left to ``factor_terms``; factors that are pure trig sums
    (``(c4 - s4)(c4 + s4)``) are refused: the source never writes them. Cached: the same
    coefficient comes back in many entries (a generic arm asks five times per polynomial).
    """
    if not isinstance(poly, sp.Add) or len(poly.args) > 8:
        return poly
    if max(_degree(t) for t in poly.args) <= 1:
        return poly
    factored = factorization(poly)
    if factored is None:
        factored = sp.factor(poly)
    if factored == poly:   # irreducible: nothing to compare
        return poly
    for factor in sp.Mul.make_args(factored):
        base = factor.base if isinstance(factor, sp.Pow) else factor
        if isinstance(base, sp.Add) and all(t.as_independent(sp.sin, sp.cos)[0].is_number
                                            for t in base.args):
            return poly
    if sp.count_ops(factored) < sp.count_ops(poly):
        return factored
    return poly


@lru_cache(maxsize=32768)
def _content_primitive(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """``expr.as_content_primitive(radical=False, clear=False)``, each sub-result cached.

    sympy's ``Add`` and ``Mul`` versions rebuild the whole tree below them on every call,
    and ``_factor_terms`` asks again at every level; these two follow them step by step
    (other nodes are sympy's own)."""
    if expr.is_Add:
        content, primitive = sp.Add(*[_keep_coeff(*_content_primitive(a))
                                      for a in expr.args]).primitive()
        if not content.is_Integer and primitive.is_Add:
            content, d = content.as_numer_denom()
            divided = primitive / d
            if any(a.as_coeff_Mul()[0].is_Integer for a in divided.args):
                primitive = divided
            else:
                content /= d
        return content, primitive
    if expr.is_Mul:
        content, args = sp.S.One, []
        for a in expr.args:
            c, p = _content_primitive(a)
            content *= c
            if p is not sp.S.One:
                args.append(p)
        return content, sp.Mul(*args)
    return expr.as_content_primitive(radical=False, clear=False)


@lru_cache(maxsize=32768)
def _factor_terms(expr: sp.Expr) -> sp.Expr:
    """``sympy.factor_terms(expr)`` (its default flags), with every sub-result cached.

    The same recursion as sympy's (content and primitive part, a common -1 taken out,
    ``gcd_terms`` of the sums), but sympy's recursion re-walks every factored coefficient
    each time it reappears inside a larger sum; here each subexpression is done once, and
    ``gcd_terms`` runs on dictionaries (:func:`~robodyn.solvers.robots.factoring.common_terms`).
    """
    if expr.is_Atom:
        return expr
    if expr.is_Pow or expr.is_Function:
        args = tuple(_factor_terms(a) for a in expr.args)
        return expr if args == expr.args else expr.func(*args)
    content, primitive = _content_primitive(expr)
    if primitive.is_Add:
        terms = [_factor_terms(a) for a in primitive.args]
        if not any(a.as_coeff_Mul()[0].extract_multiplicatively(-1) is None for a in terms):
            content, terms = -content, [-a for a in terms]
        special = {}   # unevaluated products in exponents, which gcd_terms would rewrite
        for k, a in enumerate(terms):
            exponent = a.as_base_exp()[1]
            if exponent.is_Mul and exponent != sp.Mul(*exponent.args):
                terms[k] = sp.Dummy()
                special[terms[k]] = a
        shared = None if special else common_terms(terms)
        if shared is None:
            shared = gcd_terms(sp.Add._from_args(terms), isprimitive=True, clear=False,
                               fraction=False).xreplace(special)
        primitive = shared
    elif primitive.args:
        primitive = primitive.func(*[_factor_terms(a) for a in primitive.args])
    return _keep_coeff(content, primitive, clear=False, sign=True)


@lru_cache(maxsize=8192)
def _simplify_cached(expr: sp.Expr, grouping: frozenset) -> sp.Expr:
    expr = expand_polynomial(expr)
    if expr.is_number or not isinstance(expr, sp.Add) or expr.has(sp.Float):
        return expr
    if _trig_atoms(expr):
        expr = _TrigSum(expr).combined()
    if not isinstance(expr, sp.Add):
        return expr
    # Group the terms by their "mass-like" factor (m3, Ix3, g m3...) and, inside each group,
    # by trig monomial; factor each inner coefficient (m3 (L3 + l3)², -(L3 + l3) s2).
    groups: dict[sp.Expr, dict[sp.Expr, list[sp.Expr]]] = {}
    for term in expr.args:
        parts: tuple[list, list, list] = ([], [], [])   # mass-like, trig, rest
        for f in sp.Mul.make_args(term):
            parts[_role(f, grouping)].append(f)
        mass, trig, rest = (_product(part) for part in parts)
        groups.setdefault(mass, {}).setdefault(trig, []).append(rest)
    pieces = []
    for mass, by_trig in groups.items():
        inner_terms = [_factor_inner(sp.Add(*rests)) * trig for trig, rests in by_trig.items()]
        inner = sp.Add(*inner_terms)
        if 1 < len(inner_terms) <= 4:
            refactored = _factor_inner(expand_polynomial(inner))
            if isinstance(refactored, sp.Mul):
                inner = refactored
        pieces.append(mass * inner)
    return _factor_terms(sp.Add(*pieces))


def simplify_trig(expr: sp.Expr, grouping: Iterable[sp.Symbol] = ()) -> sp.Expr:
    """A coefficient (no q̇, q̈) simplified: angle sums combined, s² + c² removed, factored.

    ``grouping`` lists the symbols by which terms are grouped before factoring (masses,
    inertias, g): ``m3 L3 s2 + m3 l3 s2`` becomes ``m3 (L3 + l3) s2``.

    >>> t2, t3, L = sp.symbols('theta2 theta3 L', real=True)
    >>> simplify_trig(L*sp.cos(t2)*sp.cos(t3) - L*sp.sin(t2)*sp.sin(t3))
    L*cos(theta2 + theta3)
    """
    return _simplify_cached(as_sympy(expr), frozenset(grouping))


def _split(term: sp.Expr, motion: frozenset) -> tuple[sp.Expr, sp.Expr]:
    """Split a product into (monomial in q̇/q̈, coefficient)."""
    monomial, coefficient = [], []
    for factor in sp.Mul.make_args(term):
        base = factor.base if isinstance(factor, sp.Pow) else factor
        (monomial if base in motion else coefficient).append(factor)
    return _product(monomial), _product(coefficient)


def readable(expr: sp.Expr, qd: Sequence[sp.Symbol] = (), qdd: Sequence[sp.Symbol] = (),
             grouping: Iterable[sp.Symbol] = ()) -> sp.Expr:
    """``expr`` collected by q̈_j, then q̇_j q̇_k, then the rest, each coefficient simplified.

    The angles need not be given: they are found from the expression itself. Terms are
    returned as one ``Add``; the printer orders them.
    """
    motion = frozenset(qd) | frozenset(qdd)
    expr = as_sympy(expr)
    collected = None if is_expanded(expr) else expand_collected(expr, motion)
    if collected is None:   # already expanded, or not a polynomial that the ring reads
        collected = {}
        for term in sp.Add.make_args(expand_polynomial(expr)):
            monomial, coefficient = _split(term, motion)
            collected.setdefault(monomial, []).append(coefficient)
    grouping = frozenset(grouping)
    return sp.Add(*[simplify_trig(sp.Add(*coefficients), grouping) * monomial
                    for monomial, coefficients in collected.items()])


def readable_matrix(matrix: sp.MatrixBase, qd: Sequence[sp.Symbol] = (),
                    qdd: Sequence[sp.Symbol] = (),
                    grouping: Iterable[sp.Symbol] = ()) -> sp.ImmutableMatrix:
    """:func:`readable` applied entry by entry; returns an ``ImmutableMatrix``."""
    grouping = tuple(grouping)
    return sp.ImmutableMatrix(matrix.rows, matrix.cols,
                              [readable(e, qd, qdd, grouping) for e in matrix])


def matrices_equal(a: sp.MatrixBase, b: sp.MatrixBase) -> bool:
    """Entry-wise :func:`vanishes` of ``a - b``."""
    return a.shape == b.shape and all(vanishes(x - y) for x, y in zip(a, b))
