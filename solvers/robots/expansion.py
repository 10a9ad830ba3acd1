"""Expanding polynomial expressions through sympy's sparse polynomials.

In: a sympy expression. Out: the same expression as ``sympy.expand`` writes it (one sum of
products), computed by :func:`expand_polynomial`.

The dynamics are polynomials in the joint rates and in the sines and cosines of the
angles, with symbolic parameters: sympy's ``expand`` multiplies them out one ``Mul`` at a
time, flattening and sorting every partial product, which dominates the readable path of a
generic arm. Here the expression is read once into a sparse polynomial over the rationals
(:class:`sympy.polys.rings.PolyRing`, dictionaries of exponent tuples), multiplied out
there, and turned back into one ``Add``. Sympy's canonical ``Add``/``Mul`` construction
makes the result the one ``expand`` gives (the tests compare the two on every exercise).

Anything the polynomial reading does not cover (floats, negative or fractional powers of
symbols, functions other than of already expanded arguments, ...) is handed to
``sympy.expand`` unchanged, so the function is always exactly ``expand``.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.orderings import lex
from sympy.polys.rings import PolyRing

__all__ = ["expand_polynomial"]


def _generators(expr: sp.Expr) -> set[sp.Expr] | None:
    """The atoms of ``expr`` as a polynomial (symbols, function values, irrational
    constants), or None when ``expr`` is not a polynomial in such atoms."""
    found: set[sp.Expr] = set()
    stack = [expr]
    seen: set[sp.Expr] = set()
    while stack:
        e = stack.pop()
        if e in seen:
            continue
        seen.add(e)
        if e.is_Rational:
            continue
        if e.is_Symbol:
            found.add(e)
        elif e.is_Add or e.is_Mul:
            stack.extend(e.args)
        elif e.is_Pow:
            if e.is_number and not e.has(sp.Float):
                found.add(e)   # sqrt(3), 2**(1/3): a constant generator
            elif e.exp.is_Integer and e.exp > 0:
                stack.append(e.base)
            else:
                return None
        elif isinstance(e, sp.Function) and not e.has(sp.Float):
            # expand() expands the arguments too: only arguments already expanded qualify.
            if any(arg != sp.expand(arg) for arg in e.args):
                return None
            found.add(e)
        elif e.is_number and not e.has(sp.Float) and not e.is_Float:
            found.add(e)   # pi, E: constant generators
        else:
            return None
    return found


def expand_polynomial(expr: sp.Expr) -> sp.Expr:
    """``sympy.expand(expr)``, computed in sparse polynomial arithmetic when ``expr`` is a
    polynomial (with rational coefficients) in symbols, function values and constants.

    >>> x, y = sp.symbols('x y')
    >>> expand_polynomial((x + sp.sin(y))**2 * (x - 1))
    x**3 + 2*x**2*sin(y) - x**2 + x*sin(y)**2 - 2*x*sin(y) - sin(y)**2
    """
    if not isinstance(expr, sp.Basic):
        expr = sp.S(expr) if isinstance(expr, int) else expr
    if expr.is_Atom or not isinstance(expr, sp.Expr):
        return sp.expand(expr)
    if all(_is_expanded_term(term) for term in sp.Add.make_args(expr)):
        return expr   # already one sum of products (the coefficients of readable())
    generators = _generators(expr)
    if not generators:
        return sp.expand(expr)
    ordered = sorted(generators, key=sp.default_sort_key)
    ring = PolyRing(ordered, QQ, lex)
    index = {g: k for k, g in enumerate(ordered)}
    memo: dict[sp.Expr, object] = {}

    def read(e: sp.Expr):
        known = memo.get(e)
        if known is not None:
            return known
        if e in index:
            value = ring.gens[index[e]]
        elif e.is_Rational:
            value = ring(QQ(int(e.p), int(e.q)))
        elif e.is_Add:
            value = ring.zero
            for arg in e.args:
                value = value + read(arg)
        elif e.is_Mul:
            value = ring.one
            for arg in e.args:
                value = value * read(arg)
        else:   # a positive integer power (checked by _generators)
            value = read(e.base) ** int(e.exp)
        memo[e] = value
        return value

    return read(expr).as_expr()


def _is_expanded_term(term: sp.Expr) -> bool:
    """True when ``term`` is a product of numbers, symbols, positive integer powers of them
    and function values of expanded arguments: what ``expand`` leaves as it is."""
    for factor in sp.Mul.make_args(term):
        base = factor
        if factor.is_Pow:
            if factor.is_number:
                continue
            if not (factor.exp.is_Integer and factor.exp > 0):
                return False
            base = factor.base
        if base.is_Symbol or base.is_Rational:
            continue
        if isinstance(base, sp.Function) and all(_expanded_argument(a) for a in base.args):
            continue
        if base.is_number:
            continue
        return False
    return True


@lru_cache(maxsize=4096)
def _expanded_argument(arg: sp.Expr) -> bool:
    """Whether a function's argument (an angle, small) is as ``expand`` writes it."""
    return arg == sp.expand(arg)
