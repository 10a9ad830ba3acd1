"""``sympy.factor`` of the readable path's small coefficients, found without its general search.

In: an expanded sum with rational coefficients whose factors are powers of symbols, sines,
cosines and constants such as √3 (a coefficient of τ, M, C, G). Out: :func:`factorization`,
exactly the tree ``sympy.factor`` returns (tests/robots/test_factoring.py compares them by
``srepr``), or None when the input is not such a sum (then the caller asks sympy).

sympy's answer is content × common monomial × the irreducible factors of what is left, each
primitive over the integers with a positive leading coefficient in sympy's generator order
(lex), powers of repeated factors collected. Factorization is unique, so any way of finding
those factors gives the same answer. sympy finds them with its multivariate search (Wang's
algorithm, with random evaluation points), which is most of the readable path's factoring
time; the dynamics' coefficients almost always have a generator of degree 1 (a length, a
centre-of-mass coordinate), and that splits them by a gcd alone:

    P = A x + B,  G = gcd(A, B),  P = G · (P / G),

where P / G = (A/G) x + B/G has degree 1 in x and coprime coefficients, so it is
irreducible (a factor free of x would divide both A/G and B/G; one with x leaves its
cofactor free of x). G is split again. Only a part with no degree-1 generator (a perfect
square such as (a + b)²) goes to the sparse ring's own ``factor_list`` -- sympy's algorithm,
without converting expressions back and forth.
"""

from __future__ import annotations

import sympy as sp
from sympy.core.exprtools import decompose_power
from sympy.core.mul import _keep_coeff
from sympy.polys.domains import ZZ
from sympy.polys.orderings import lex
from sympy.polys.polyutils import _sort_gens
from sympy.polys.rings import PolyRing

__all__ = ["factorization", "monomials", "common_terms"]


def monomials(poly: sp.Expr) -> list[tuple[sp.Expr, dict]] | None:
    """[(rational coefficient, {base: exponent})] of an expanded sum, or None."""
    terms = []
    for term in sp.Add.make_args(poly):
        coefficient, rest = term.as_coeff_Mul()
        if not coefficient.is_Rational:
            return None
        powers: dict = {}
        for factor in sp.Mul.make_args(rest):
            # An irrational constant (sqrt(3)) is a generator of its own, as factor sees it.
            base, exponent = (factor, sp.S.One) if factor.is_number else factor.as_base_exp()
            if not (exponent.is_Integer and exponent > 0):
                return None
            powers[base] = powers.get(base, 0) + int(exponent)
        terms.append((coefficient, powers))
    return terms


def _split_by_degree_one(poly, gens: int) -> list:
    """The irreducible factors of a primitive ``poly`` (no monomial factor), with repeats."""
    pending, found = [poly], []
    while pending:
        p = pending.pop()
        if p.is_ground:
            continue
        x = next((k for k in range(gens) if p.degree(k) == 1), None)
        if x is None:
            found.extend(f for f, k in p.factor_list()[1] for _ in range(k))
            continue
        with_x, without = {}, {}
        for monomial, coefficient in p.items():
            if monomial[x]:
                with_x[monomial[:x] + (0,) + monomial[x + 1:]] = coefficient
            else:
                without[monomial] = coefficient
        common = p.ring.from_dict(with_x).gcd(p.ring.from_dict(without))
        found.append(p.exquo(common))
        pending.append(common)
    return found


def factorization(poly: sp.Expr) -> sp.Expr | None:
    """``sympy.factor(poly)`` for an expanded sum of two or more monomials with rational
    coefficients (see the module docstring); None for anything else."""
    terms = monomials(poly)
    if terms is None or len(terms) < 2:
        return None
    content = sp.Rational(sp.igcd(*(abs(c.p) for c, _ in terms)),
                          sp.ilcm(*(c.q for c, _ in terms)))
    generators = _sort_gens(list(set().union(*(powers for _, powers in terms))))
    common = {base: min(powers.get(base, 0) for _, powers in terms) for base in terms[0][1]}
    common = {base: e for base, e in common.items() if e > 0}
    ring = PolyRing(generators, ZZ, lex)
    primitive = ring.from_dict({
        tuple(powers.get(g, 0) - common.get(g, 0) for g in generators): int(c / content)
        for c, powers in terms})
    if ring.domain.is_negative(primitive.LC):
        content, primitive = -content, -primitive
    counted: dict = {}
    for factor in _split_by_degree_one(primitive, len(generators)):
        if ring.domain.is_negative(factor.LC):
            factor = -factor
        counted[factor] = counted.get(factor, 0) + 1
    product = sp.Mul(*(base ** e for base, e in common.items()),
                     *(_as_expr(f, generators) ** k for f, k in counted.items()))
    return _keep_coeff(content, product)


def _as_expr(factor, generators: list[sp.Expr]) -> sp.Expr:
    """A ring element as sympy's ``Poly.as_expr`` writes it."""
    return sp.Add(*(sp.Mul(sp.Integer(int(c)), *(sp.Pow(g, e) for g, e in zip(generators, m) if e))
                    for m, c in factor.items()))


def common_terms(terms: list[sp.Expr]) -> sp.Expr | None:
    """``gcd_terms(Add(*terms), isprimitive=True, clear=False, fraction=False)``: the sum
    with what all its terms share taken out, or None when sympy must do it (fewer than two
    terms, a denominator, a float).

    The same steps as sympy's ``_gcd_terms`` -- each term split into a rational coefficient
    and {base: exponent} by ``decompose_power`` (an ``Add`` base's content moved to the
    coefficient), the coefficients' gcd and the bases' least exponents taken out, each term
    and the common part written back by the same sympy operations -- on plain dictionaries
    instead of its ``Term``/``Factors`` objects, which are most of its time here.
    """
    split = []
    for term in (t for t in terms if t):   # sympy drops zero terms the same way
        if not term.is_commutative:
            return None
        coefficient, factors = term.as_coeff_mul()
        if not coefficient.is_Rational:
            return None
        powers: dict = {}
        for factor in factors:
            base, exponent = decompose_power(factor)
            if exponent <= 0 or base.is_Number:   # a denominator, a float
                return None
            if base.is_Add:
                content, base = base.primitive()
                coefficient *= content ** exponent
            powers[base] = powers.get(base, 0) + exponent
        split.append((coefficient, powers))
    if len(split) < 2:
        return None
    shared_number = split[0][0]
    shared = dict(split[0][1])
    for coefficient, powers in split[1:]:
        shared_number = shared_number.gcd(coefficient)
        shared = {b: min(e, powers[b]) for b, e in shared.items() if b in powers}
    numerators = []
    for coefficient, powers in split:
        rest = {b: e - shared.get(b, 0) for b, e in powers.items() if e != shared.get(b, 0)}
        numerators.append((coefficient / shared_number) * (_powers_expr(rest) / sp.S.One))
    common = shared_number * (_powers_expr(shared) / sp.S.One)
    numerator = sp.Add(*numerators)
    number, factors = common.as_coeff_Mul()
    if not number.is_Integer and numerator.is_Add:
        n, d = number.as_numer_denom()
        divided = numerator / d
        if any(a.as_coeff_Mul()[0].is_Integer for a in divided.args):
            numerator, number = divided, n
    return _keep_coeff(number, factors * numerator / sp.S.One, clear=False)


def _powers_expr(powers: dict) -> sp.Expr:
    """``Factors(powers).as_expr()``."""
    args = []
    for base, exponent in powers.items():
        if exponent != 1:
            b, e = base.as_base_exp()
            args.append(b ** _keep_coeff(sp.Integer(exponent), e))
        else:
            args.append(base)
    return sp.Mul(*args)
