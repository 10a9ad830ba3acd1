"""The rules behind robodyn's textbook notation, shared by its printers (:mod:`.notation`).

- :func:`symbol_parts` / :func:`symbol_latex`: a symbol name -> base, subscript and dots
  (``theta2_dot`` -> θ̇₂, ``Ixx1`` -> I_{xx1});
- :func:`trig_subscript`: ``cos(theta2 + theta3)`` -> the ``23`` of c₂₃ when both are joints;
- :func:`factor_rank`: the textbook order of the factors of a product (m₃ L₃ s₂ θ̈₂);
- :func:`positive_first`: a sum that would open with a minus, positive terms first
  (b² − a², z − h);
- :func:`sign_absorbed`: a product that would open with a minus takes it into one of its
  sums (−πρ(a − b)(a + b) -> πρ(b − a)(a + b)).

>>> symbol_parts("theta2_ddot"), symbol_latex("Ixx1")
(('theta', '2', 2), 'I_{xx1}')
"""

from __future__ import annotations

from typing import Mapping

import sympy as sp

from robodyn.solvers.expressions.greek import GREEK, PARSER_NAMES

__all__ = ["symbol_parts", "symbol_latex", "trig_subscript", "factor_rank", "positive_first",
           "sign_absorbed"]

# Longest first, so that "theta" wins over "eta".
_GREEK_BY_LENGTH = sorted(GREEK, key=len, reverse=True)
_DERIVATIVES = (("_ddot", 2), ("_dot", 1))


def symbol_parts(name: str) -> tuple[str, str, int]:
    """Split a symbol name into (base, subscript, number of time derivatives).

    >>> symbol_parts("theta2_dot"), symbol_parts("Ixx1"), symbol_parts("Le"), symbol_parts("rho")
    (('theta', '2', 1), ('I', 'xx1', 0), ('L', 'e', 0), ('rho', '', 0))
    """
    dots = 0
    for suffix, count in _DERIVATIVES:
        if name.endswith(suffix) and len(name) > len(suffix):
            name, dots = name[: -len(suffix)], count
            break
    if "_" in name:
        base, _, sub = name.partition("_")
        if base:
            return base, sub.replace("_", ""), dots
    for greek in _GREEK_BY_LENGTH:
        rest = name[len(greek):]
        # A Greek base only when what follows is an index, so "pix" stays p_{ix}.
        if name.startswith(greek) and (not rest or rest[0].isdigit()):
            return greek, rest, dots
    return name[:1], name[1:], dots


# A Greek command only where the parser reads it back as the same symbol: it reads
# ``\vartheta`` as theta and refuses ``\Pi``, so the symbols vartheta and Pi print as their
# names (``vartheta``, ``Pi``), which it reads back as themselves.
_PRINTED_GREEK = frozenset(name for name in GREEK if PARSER_NAMES.get(name) == name)


def _base_latex(base: str) -> str:
    return "\\" + base if base in _PRINTED_GREEK else base


def symbol_latex(name: str, *, bold: bool = False) -> str:
    r"""The textbook LaTeX of a symbol name: ``theta2_ddot`` -> ``\ddot{\theta}_{2}``."""
    base, sub, dots = symbol_parts(name)
    tex = _base_latex(base)
    if bold:
        tex = rf"\mathbf{{{tex}}}"
    if dots:
        tex = rf"\{'d' * dots}ot{{{tex}}}"
    if sub:
        tex += f"_{{{sub}}}"
    return tex


def trig_subscript(argument: sp.Expr, joints: Mapping[sp.Symbol, str]) -> str | None:
    """``"23"`` for theta2 + theta3 when both are joints; None when plain notation is due."""
    terms = sp.Add.make_args(argument)
    if not joints or not all(term in joints for term in terms):
        return None
    return "".join(sorted((joints[term] for term in terms), key=int))


def _has_rate(expr: sp.Expr) -> bool:
    return any(symbol_parts(symbol.name)[2] for symbol in expr.free_symbols
               if isinstance(symbol, sp.Symbol))


def factor_rank(factor: sp.Expr, joints: Mapping[sp.Symbol, str]) -> tuple:
    """Where a factor goes in a textbook product (Craig's m₂ l₁ l₂ s₂ θ̇₂²,
    m₂ l₁ l₂ c₂ (2θ̈₁ + θ̈₂)): numbers, masses, other constants, sums of constants, sines and
    cosines, joint rates (q̇ then q̈), then sums of rates; each group by joint index."""
    base = factor.base if factor.is_Pow else factor
    if base.is_Number:
        return (0, "")
    if base.is_NumberSymbol:
        return (0, str(base))
    if isinstance(base, (sp.sin, sp.cos)):
        sub = trig_subscript(base.args[0], joints)
        return (4, sub or "", 0 if isinstance(base, sp.sin) else 1, sp.default_sort_key(base))
    if base.is_Symbol:
        stem, sub, dots = symbol_parts(base.name)
        if dots:
            return (4 + dots, sub, dots)
        if stem == "m":
            return (1, sub)
        return (2, sp.default_sort_key(base))
    if base.is_Add:
        return (7 if _has_rate(base) else 3, sp.default_sort_key(base))
    return (8, sp.default_sort_key(base))


def _negative(term) -> bool:
    return bool(term.as_coeff_Mul()[0].is_negative)


def positive_first(printer, expr) -> list | None:
    """The terms of a sum that would open with a minus, positive ones first, as a teacher
    writes them: b² − a², (z − h); None when the sum already opens with a positive term or
    has none."""
    terms = printer._as_ordered_terms(expr, order=None)
    if not terms or not _negative(terms[0]) or all(_negative(t) for t in terms):
        return None
    return [t for t in terms if not _negative(t)] + [t for t in terms if _negative(t)]


def _mixed(terms) -> bool:
    signs = {_negative(term) for term in terms}
    return signs == {True, False}


def sign_absorbed(product: sp.Expr) -> sp.Expr | None:
    """A product that opens with a minus and has a factor sum of mixed signs, with the
    minus taken into that sum (raised to an odd power, such as a denominator):
    −πρ(a − b)(a + b) -> πρ(b − a)(a + b), −m/(a − b) -> m/(b − a). None when there is no
    minus or no such sum. The value is the same; only the printed form changes.

    >>> a, b, m = sp.symbols("a b m")
    >>> sorted(map(str, sign_absorbed(-m * (a - b) * (a + b)).args))
    ['-a + b', 'a + b', 'm']
    """
    coeff, rest = product.as_coeff_Mul()
    if not coeff.is_negative:
        return None
    factors = list(sp.Mul.make_args(rest))
    for index, factor in enumerate(factors):
        base, exponent = factor.as_base_exp()
        if base.is_Add and exponent.is_Integer and exponent % 2 == 1 and _mixed(base.args):
            negated = sp.Add(*[-term for term in base.args])
            factors[index] = negated if exponent == 1 else sp.Pow(negated, exponent, evaluate=False)
            lead = [] if coeff == -1 else [-coeff]
            return sp.Mul(*lead, *factors, evaluate=False)
    return None
