"""Expanding polynomial expressions through sympy's sparse polynomials.

In: a sympy expression. Out: the same expression as ``sympy.expand`` writes it (one sum of
products), computed by :func:`expand_polynomial`.

The dynamics are polynomials in the joint rates and in the sines and cosines of the
angles, with symbolic parameters: sympy's ``expand`` multiplies them out one ``Mul`` at a
time, flattening and sorting every partial product, which dominates the readable path of a
generic arm. Here the expression is read once into a sparse polynomial over the rationals
(:class:`sympy.polys.rings.PolyRing`, dictionaries of exponent tuples), multiplied out
there, and turned back into one ``Add``. Sympy's canonical ``Add``/``Mul`` construction
makes the result the one ``expand`` gives, structurally (tests/robots/test_expansion.py
compares the two; the golden solutions of every exercise are unchanged by it).

Anything the polynomial reading does not cover (floats, negative or fractional powers of
symbols, functions other than of already expanded arguments, ...) is handed to
``sympy.expand`` unchanged, so the function is always exactly ``expand``.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.core.basic import _args_sortkey
from sympy.polys.domains import QQ
from sympy.polys.orderings import lex
from sympy.polys.rings import PolyRing

__all__ = ["expand_polynomial", "expand_collected", "expanded_derivative", "is_expanded"]


def _generators(expr: sp.Expr) -> dict[sp.Expr, sp.Expr] | None:
    """{node: generator} for the atoms of ``expr`` as a polynomial (symbols, function
    values, irrational constants), or None when ``expr`` is not a polynomial in such atoms.
    A function value's generator has its arguments expanded, as ``expand`` writes it."""
    found: dict[sp.Expr, sp.Expr] = {}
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
            found[e] = e
        elif e.is_Add or e.is_Mul:
            stack.extend(e.args)
        elif e.is_Pow:
            if e.is_number and not e.has(sp.Float):
                found[e] = e   # sqrt(3), 2**(1/3): a constant generator
            elif e.exp.is_Integer and e.exp > 0:
                stack.append(e.base)
            else:
                return None
        elif isinstance(e, sp.Function) and not e.has(sp.Float):
            # expand() expands the arguments too: sin(2*(a + b)) is sin(2*a + 2*b).
            if all(_expanded_argument(arg) for arg in e.args):
                found[e] = e
            else:
                generator = e.func(*(sp.expand(arg) for arg in e.args))
                if not isinstance(generator, sp.Function):
                    return None
                found[e] = generator
        elif e.is_number and not e.has(sp.Float) and not e.is_Float:
            found[e] = e   # pi, E: constant generators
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
    if is_expanded(expr):
        return expr   # already one sum of products (the coefficients of readable())
    read = _read(expr)
    if read is None:
        return sp.expand(expr)
    return _as_sum(*read)


def expanded_derivative(expr: sp.Expr, variable: sp.Symbol) -> sp.Expr:
    """``sympy.expand(sympy.diff(expr, variable))``, differentiated in the sparse polynomial
    ring: ∂/∂g of each generator times dg/d(variable), where sin(u)' = cos(u) u' and
    cos(u)' = -sin(u) u' for an argument u linear in ``variable`` (the partner sine or
    cosine joins the generators). Anything else is left to sympy.

    >>> t, m = sp.symbols('t m')
    >>> expanded_derivative(m*sp.sin(2*t)*(sp.cos(t) + 1), t)
    -m*sin(t)*sin(2*t) + 2*m*cos(t)*cos(2*t) + 2*m*cos(2*t)
    """
    if not isinstance(expr, sp.Expr) or expr.is_Atom:
        return sp.diff(expr, variable)
    generators = _generators(expr)
    rates = _generator_rates(generators, variable) if generators else None
    if rates is None:
        return sp.expand(sp.diff(expr, variable))
    partners = {partner for _, partner in rates.values() if partner is not None}
    poly, ordered = _read(expr, generators, partners)
    position = {g: k for k, g in enumerate(ordered)}
    ring = poly.ring
    result = ring.zero
    for generator, (rate, partner) in rates.items():
        if rate == 0:
            continue
        factor = ring(QQ(int(rate.p), int(rate.q)))
        if partner is not None:
            factor = factor * ring.gens[position[partner]]
        result = result + poly.diff(ring.gens[position[generator]]) * factor
    return _as_sum(result, ordered)


def _generator_rates(generators: dict, variable: sp.Symbol) -> dict | None:
    """{generator: (rational rate, partner or None)}: d generator/d variable = rate ×
    partner (× 1 without one); None when a generator's derivative is not of that form."""
    rates = {}
    for generator in set(generators.values()):
        if generator == variable:
            rates[generator] = (sp.S.One, None)
        elif variable not in generator.free_symbols:
            rates[generator] = (sp.S.Zero, None)
        elif isinstance(generator, (sp.sin, sp.cos)):
            rate = sp.diff(generator.args[0], variable)
            if not rate.is_Rational:
                return None
            if isinstance(generator, sp.sin):
                rates[generator] = (rate, sp.cos(generator.args[0]))
            else:
                rates[generator] = (-rate, sp.sin(generator.args[0]))
            if not isinstance(rates[generator][1], (sp.sin, sp.cos)):
                return None
        else:
            return None
    return rates


def _as_sum(poly, generators: list[sp.Expr]) -> sp.Expr:
    """The polynomial as sympy's canonical sum of products, built directly (see
    :func:`_folded` and :func:`_products`)."""
    items = _folded(poly, generators)
    if items is None:
        return poly.as_expr()
    constant, terms = None, []
    for factors, number in _products(items, generators):
        if not factors:
            constant = number
            continue
        factors.sort(key=_args_sortkey)
        if number != 1:
            factors.insert(0, number)
        terms.append(factors[0] if len(factors) == 1 else sp.Mul._from_args(factors, True))
    if constant is None and not terms:
        return sp.S.Zero
    terms.sort(key=_args_sortkey)
    if constant is not None:
        terms.insert(0, constant)
    return terms[0] if len(terms) == 1 else sp.Add._from_args(terms, True)


def expand_collected(expr: sp.Expr, by: frozenset) -> dict[sp.Expr, list[sp.Expr]] | None:
    """The terms of ``expand_polynomial(expr)`` collected by their factors in ``by``
    (generators, e.g. the joint rates): {product of those factors: [the terms' other
    factors]}, each product as ``Mul`` would write it; None when ``expr`` is not read as a
    polynomial (see :func:`expand_polynomial`). The same as splitting each term of the
    expansion, without building and sorting the whole expanded sum first.

    >>> x, y = sp.symbols('x y')
    >>> expand_collected((x + 2*y) * (x - y), frozenset([x]))
    {x**2: [1], x: [y], 1: [-2*y**2]}
    """
    if not isinstance(expr, sp.Expr) or expr.is_Atom:
        return None
    read = _read(expr)
    if read is None:
        return None
    poly, generators = read
    items = _folded(poly, generators)
    if items is None:
        return None
    collected: dict[sp.Expr, list[sp.Expr]] = {}
    inside = [g in by for g in generators]
    for factors, number in _products(items, generators, inside):
        chosen, others = factors
        chosen.sort(key=_args_sortkey)
        others.sort(key=_args_sortkey)
        if number != 1 or not others:
            others.insert(0, number)
        collected.setdefault(_ordered_product(chosen), []).append(_ordered_product(others))
    return collected


def _ordered_product(factors: list[sp.Expr]) -> sp.Expr:
    if not factors:
        return sp.S.One
    return factors[0] if len(factors) == 1 else sp.Mul._from_args(factors, True)


def _read(expr: sp.Expr, generators: dict | None = None, extra=()):
    """(``expr`` as a sparse polynomial, its generators in order, with ``extra`` ones), or
    None when it is not a polynomial with rational coefficients in symbols, function
    values and constants."""
    generators = generators or _generators(expr)
    if not generators:
        return None
    ordered = sorted(set(generators.values()) | set(extra), key=sp.default_sort_key)
    ring = PolyRing(ordered, QQ, lex)
    position = {g: k for k, g in enumerate(ordered)}
    index = {node: position[generator] for node, generator in generators.items()}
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

    return read(expr), ordered


def _folded(poly, generators: list[sp.Expr]) -> dict[tuple, sp.Expr] | None:
    """{exponents: rational number} of ``poly``, zero terms dropped. One square root of an
    integer among the generators (sqrt(3) of a 30° twist) is folded as sympy folds it,
    sqrt(3)² = 3; None for other constants (then sympy builds the expression)."""
    constants = [k for k, g in enumerate(generators) if g.is_number]
    root = None
    if constants:
        g = generators[constants[0]]
        if len(constants) > 1 or not (g.is_Pow and g.base.is_Integer and g.base > 0
                                      and g.exp == sp.S.Half):
            return None
        root = constants[0]
    collected: dict[tuple, sp.Expr] = {}   # the factors' exponents -> rational coefficient
    for monomial, coefficient in poly.items():
        number = sp.Rational(int(coefficient.numerator), int(coefficient.denominator))
        if root is not None and monomial[root] > 1:
            exponent = monomial[root]
            number *= generators[root].base ** (exponent // 2)
            monomial = monomial[:root] + (exponent % 2,) + monomial[root + 1:]
        collected[monomial] = collected.get(monomial, 0) + number
    return {m: number for m, number in collected.items() if number != 0}


def _products(items: dict, generators: list[sp.Expr], inside: list[bool] | None = None):
    """(factors, number) of each term: its generators' powers as a list, or, with
    ``inside``, as two lists (those marked inside, the others). Powers are built once."""
    powers: dict[tuple[int, int], sp.Expr] = {}
    for monomial, number in items.items():
        if inside is None:
            factors = []
        else:
            factors = ([], [])
        for k, exponent in enumerate(monomial):
            if exponent:
                factor = powers.get((k, exponent))
                if factor is None:
                    factor = powers[(k, exponent)] = generators[k] ** exponent
                (factors if inside is None else factors[0 if inside[k] else 1]).append(factor)
        yield factors, number


def is_expanded(expr: sp.Expr) -> bool:
    """Whether ``expr`` is already one sum of products as ``expand`` writes them."""
    return all(_is_expanded_term(term) for term in sp.Add.make_args(expr))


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
