"""The exact zero test of the dynamics' trigonometric polynomials, in sparse polynomial arithmetic.

In: a sympy expression -- typically the difference of two readable forms (Newton-Euler's τ
minus Euler-Lagrange's, Ṁ - 2C plus its transpose). Out: :func:`identically_zero`, True
exactly when the expression is zero for every value of its symbols.

It reads the expression once into a sparse polynomial over the rationals
(:class:`sympy.polys.rings.PolyRing`) whose generators are the symbols, s_j = sin x_j and
c_j = cos x_j of each angle x_j, and one square root √n (the 30° twists' √3). A sine or
cosine of an integer combination of angles (θ2 + θ3, θ2 - θ3, 2θ1) is written there by the
angle-sum formulas. The polynomial P is then reduced: s_j² → 1 - c_j², √n² → n.

Why that is a proof: s_j² + c_j² - 1 (and √n² - n) have pairwise coprime leading terms, so
they are a Gröbner basis and the reduced form R (sine degree ≤ 1, √n degree ≤ 1) is unique
for P modulo them. R = 0 means P is zero. Conversely, write R = A + s_j B with A, B free of
s_j: if R vanished for every angle, then x_j and -x_j give A + sin(x_j) B = A - sin(x_j) B =
0, so A and B vanish for every c_j in (-1, 1), hence are zero as polynomials in c_j; by
induction over the angles and the free symbols, R = 0. So P vanishes identically iff R = 0.
√n is irrational, so A + √n B = 0 with rational-coefficient A, B forces A = B = 0.

What it does not read (floats, π, other functions, angles with constant offsets, several
square roots, ...) goes to :func:`robodyn.solvers.expressions.trig.vanishes`, the general
test (sympy's ``expand_trig`` and ``expand``), so the answer is always exact. This one is
several times faster on a generic arm's τ, where the general test expands the angle sums
of expressions of thousands of terms through sympy's ``Mul`` and ``Add``.

>>> a, b, m = sp.symbols("a b m", real=True)
>>> identically_zero(m*sp.sin(a + b) - m*sp.sin(a)*sp.cos(b) - m*sp.cos(a)*sp.sin(b))
True
>>> identically_zero(sp.sin(a)**2 + sp.cos(a)**2)
False
"""

from __future__ import annotations

from functools import lru_cache
from math import comb

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyRing

from robodyn.solvers.expressions.trig import vanishes

__all__ = ["identically_zero", "TrigPolynomials", "Unreadable"]


class Unreadable(Exception):
    """An expression outside the polynomial reading (the caller then asks sympy)."""


@lru_cache(maxsize=4096)
def _angle_combination(arg: sp.Expr) -> dict[sp.Symbol, int]:
    """{angle symbol: integer multiple} of a trig function's argument (2 (θ2 + θ3) too),
    or Unreadable."""
    combination = {}
    for term, coefficient in sp.expand(arg).as_coefficients_dict().items():
        if not (term.is_Symbol and coefficient.is_Integer):
            raise Unreadable
        combination[term] = int(coefficient)
    return combination


def _survey(exprs) -> tuple[set, set, set]:
    """(free symbols, angle symbols, square roots) of ``exprs``, or Unreadable."""
    symbols, angles, roots = set(), set(), set()
    seen: set = set()
    stack = list(exprs)
    while stack:
        e = stack.pop()
        if e in seen:
            continue
        seen.add(e)
        if e.is_Rational:
            continue
        if e.is_Symbol:
            symbols.add(e)
        elif e.is_Add or e.is_Mul:
            stack.extend(e.args)
        elif e.is_Pow and e.base.is_Integer and e.base > 1 and e.exp == sp.S.Half:
            roots.add(e)
        elif e.is_Pow and e.exp.is_Integer and e.exp > 0:
            stack.append(e.base)
        elif isinstance(e, (sp.sin, sp.cos)):
            angles.update(_angle_combination(e.args[0]))
        else:
            raise Unreadable
    if len(roots) > 1:
        raise Unreadable   # √2 √3 = √6: several roots are not independent generators
    return symbols, angles, roots


class TrigPolynomials:
    """The ring of some expressions (:meth:`of`), sin/cos of integer combinations of their
    angles as its elements, their reading (:meth:`read`), derivatives with respect to an
    angle or a symbol (:meth:`derivative`) and the reduced form (:meth:`reduced_terms`)."""

    @classmethod
    def of(cls, exprs) -> "TrigPolynomials":
        """The ring in which all of ``exprs`` (expressions or matrices) can be read; raises
        Unreadable when one of them is outside the reading (see the module docstring)."""
        flat = []
        for e in exprs:
            flat.extend(e if isinstance(e, sp.MatrixBase) else (e,))
        return cls(*_survey(flat))

    def __init__(self, symbols: set, angles: set, roots: set):
        angles = sorted(angles, key=sp.default_sort_key)
        others = sorted(symbols | roots, key=sp.default_sort_key)
        self.sines = {x: sp.Dummy(f"s_{x}") for x in angles}
        self.cosines = {x: sp.Dummy(f"c_{x}") for x in angles}
        generators = [*self.sines.values(), *self.cosines.values(), *others]
        self.ring = PolyRing(generators, QQ)
        self.index = {g: k for k, g in enumerate(generators)}
        self.generator = {g: self.ring.gens[k] for g, k in self.index.items()}
        self.roots = [(self.index[r], int(r.base)) for r in roots]
        self.pairs = [(self.index[self.sines[x]], self.index[self.cosines[x]]) for x in angles]
        self._multiples: dict[tuple[sp.Symbol, int], tuple] = {}

    def _multiple(self, x: sp.Symbol, k: int) -> tuple:
        """(sin k x, cos k x) for k ≥ 0, by the angle-sum formulas."""
        known = self._multiples.get((x, k))
        if known is not None:
            return known
        if k == 0:
            value = (self.ring.zero, self.ring.one)
        else:
            s, c = self.generator[self.sines[x]], self.generator[self.cosines[x]]
            sk, ck = self._multiple(x, k - 1)
            value = (sk * c + ck * s, ck * c - sk * s)
        self._multiples[(x, k)] = value
        return value

    def sin_cos(self, arg: sp.Expr) -> tuple:
        """(sin arg, cos arg) for an integer combination of angles."""
        s, c = self.ring.zero, self.ring.one
        for x, k in _angle_combination(arg).items():
            sk, ck = self._multiple(x, abs(k))
            if k < 0:
                sk = -sk
            s, c = s * ck + c * sk, c * ck - s * sk
        return s, c

    def read(self, expr: sp.Expr):
        """``expr`` as a ring element (angle sums written with single angles)."""
        memo: dict = {}

        def value(e):
            known = memo.get(e)
            if known is not None:
                return known
            if e in self.generator:
                result = self.generator[e]
            elif e.is_Rational:
                result = self.ring(QQ(int(e.p), int(e.q)))
            elif e.is_Add:
                result = self.ring.zero
                for arg in e.args:
                    result = result + value(arg)
            elif e.is_Mul:
                result = self.ring.one
                for arg in e.args:
                    result = result * value(arg)
            elif isinstance(e, (sp.sin, sp.cos)):
                s, c = self.sin_cos(e.args[0])
                result = s if isinstance(e, sp.sin) else c
            else:   # a positive integer power (checked by _survey)
                result = value(e.base) ** int(e.exp)
            memo[e] = result
            return result

        return value(expr)

    def derivative(self, poly, variable: sp.Symbol):
        """∂poly/∂variable: for an angle x, ∂/∂s_x · c_x - ∂/∂c_x · s_x (plus x itself)."""
        result = self.ring.zero
        if variable in self.sines:
            s, c = self.generator[self.sines[variable]], self.generator[self.cosines[variable]]
            result = poly.diff(s) * c - poly.diff(c) * s
        if variable in self.generator:
            result = result + poly.diff(self.generator[variable])
        return result

    def reduced_terms(self, poly) -> dict:
        """``poly``'s terms modulo s² + c² = 1 (sine degree ≤ 1) and √n² = n."""
        terms: dict[tuple, object] = {}
        for monomial, coefficient in poly.items():
            expansion = [(list(monomial), coefficient)]
            for root, n in self.roots:
                e = monomial[root]
                if e > 1:
                    for exponents, _ in expansion:
                        exponents[root] = e % 2
                    expansion = [(exponents, c * n ** (e // 2)) for exponents, c in expansion]
            for s, c in self.pairs:
                e = monomial[s]
                if e < 2:
                    continue
                half = e // 2   # s^e = s^(e mod 2) (1 - c²)^half
                spread = []
                for exponents, number in expansion:
                    for t in range(half + 1):
                        new = list(exponents)
                        new[s] = e % 2
                        new[c] += 2 * t
                        spread.append((new, number * comb(half, t) * (-1) ** t))
                expansion = spread
            for exponents, number in expansion:
                key = tuple(exponents)
                total = terms.get(key, 0) + number
                if total:
                    terms[key] = total
                else:
                    terms.pop(key, None)
        return terms


def identically_zero(expr: sp.Expr) -> bool:
    """True when ``expr`` is zero for every value of its symbols (angles independent, as
    joint variables are); see the module docstring for the proof."""
    expr = sp.Integer(expr) if isinstance(expr, int) else expr
    if expr == 0:
        return True
    try:
        polynomials = TrigPolynomials.of((expr,))
        poly = polynomials.read(expr)
    except Unreadable:
        return vanishes(expr)
    return not polynomials.reduced_terms(poly)
