"""Textbook notation for sympy objects: the one LaTeX printer and a unicode printer.

In: sympy expressions, matrices and the display nodes of :mod:`robodyn.solvers.unevaluated`;
the joint variables of the robot (``{theta2: "2", ...}``) so that ``cos(theta2 + theta3)``
prints as ``c_{23}``. Out: LaTeX strings (``latex``) or terminal text (``unicode``).

Symbol names follow one rule (:func:`symbol_parts`): a ``_dot``/``_ddot`` suffix is a time
derivative; a Greek name or a single leading letter is the base; the rest is the subscript
(``theta2`` -> θ₂, ``Ixx1`` -> I_{xx1}, ``Le`` -> L_e, ``m1`` -> m₁).

>>> import sympy as sp
>>> t2, t3 = sp.symbols("theta2 theta3")
>>> latex(sp.cos(t2 + t3) * sp.Symbol("theta2_dot"), joints={t2: "2", t3: "3"})
'\\\\dot{\\\\theta}_{2} c_{23}'
"""

from __future__ import annotations

import re
from typing import Mapping

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter as _SympyLatexPrinter
from sympy.printing.precedence import PRECEDENCE, precedence_traditional
from sympy.printing.pretty.pretty import PrettyPrinter as _SympyPrettyPrinter
from sympy.printing.pretty.pretty_symbology import pretty_symbol
from sympy.printing.pretty.stringpict import prettyForm

from robodyn.solvers.exercise.abbreviations import joint_indices
from robodyn.solvers.expressions.greek import GREEK, PARSER_NAMES
from robodyn.solvers.unevaluated import CrossProduct
from robodyn.templates.units_text import UNIT_SPACE, UnitText, unit_latex, unit_unicode

__all__ = [
    "LatexPrinter", "UnicodePrinter", "latex", "unicode", "symbol_parts", "symbol_latex",
    "joint_indices", "unicode_block", "GREEK",
]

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


def _trig_subscript(argument: sp.Expr, joints: Mapping[sp.Symbol, str]) -> str | None:
    """``"23"`` for theta2 + theta3 when both are joints; None when plain notation is due."""
    terms = sp.Add.make_args(argument)
    if not joints or not all(term in joints for term in terms):
        return None
    return "".join(sorted((joints[term] for term in terms), key=int))


def _factor_rank(factor: sp.Expr, joints: Mapping[sp.Symbol, str]) -> tuple:
    """Where a factor goes in a textbook product: numbers, masses, other constants, sums,
    joint rates (q̇ then q̈), then sines and cosines, each group by joint index."""
    base = factor.base if factor.is_Pow else factor
    if base.is_Number:
        return (0, "")
    if base.is_NumberSymbol:
        return (0, str(base))
    if isinstance(base, (sp.sin, sp.cos)):
        sub = _trig_subscript(base.args[0], joints)
        return (6, sub or "", 0 if isinstance(base, sp.sin) else 1, sp.default_sort_key(base))
    if base.is_Symbol:
        stem, sub, dots = symbol_parts(base.name)
        if dots:
            return (4 + dots // 2, sub, dots)
        if stem == "m":
            return (1, sub)
        return (2, sp.default_sort_key(base))
    if base.is_Add:
        return (3, sp.default_sort_key(base))
    return (7, sp.default_sort_key(base))


def _negative(term) -> bool:
    return bool(term.as_coeff_Mul()[0].is_negative)


def _positive_first(printer, expr) -> list | None:
    """The terms of a sum that would open with a minus, positive ones first, as a teacher
    writes them: b² − a², (z − h); None when the sum already opens with a positive term or
    has none."""
    terms = printer._as_ordered_terms(expr, order=None)
    if not terms or not _negative(terms[0]) or all(_negative(t) for t in terms):
        return None
    return [t for t in terms if not _negative(t)] + [t for t in terms if _negative(t)]


class LatexPrinter(_SympyLatexPrinter):
    """sympy's LaTeX printer with robodyn's notation.

    Settings: ``joint_indices={theta2: "2", ...}`` enables c_{i}/s_{ij}; matrices print as
    ``pmatrix``; display nodes print in stored order.
    """

    _default_settings = {**_SympyLatexPrinter._default_settings, "joint_indices": {}}

    def __init__(self, settings=None):
        settings = dict(settings or {})
        settings.setdefault("mat_str", "pmatrix")
        settings.setdefault("mat_delim", "")
        super().__init__(settings)
        self._joints = dict(self._settings["joint_indices"])

    # -- symbols and functions ---------------------------------------------------------
    def _print_Symbol(self, expr, style="plain"):
        return symbol_latex(expr.name, bold=style == "bold")

    _print_Dummy = _print_Symbol

    def _print_MatrixSymbol(self, expr):
        rows, cols = expr.shape
        return symbol_latex(expr.name, bold=cols == 1 and rows != 1)

    def _trig(self, expr, letter: str, exp=None):
        sub = _trig_subscript(expr.args[0], self._joints)
        if sub is None:
            # sympy's own trig printing would dispatch back here: write \cos{\left(x \right)}.
            name = r"\%s" % type(expr).__name__
            if exp is not None:
                name += "^{%s}" % exp
            return r"%s{\left(%s \right)}" % (name, self._print(expr.args[0]))
        tex = f"{letter}_{{{sub}}}"
        return tex if exp is None else f"{tex}^{{{exp}}}"

    def _print_cos(self, expr, exp=None):
        return self._trig(expr, "c", exp)

    def _print_sin(self, expr, exp=None):
        return self._trig(expr, "s", exp)

    def _print_sign(self, expr, exp=None):
        """sgn, as textbooks write the sign of a velocity (Coulomb friction)."""
        tex = r"\operatorname{sgn}{\left(%s \right)}" % self._print(expr.args[0])
        return tex if exp is None else r"%s^{%s}" % (tex, exp)

    # -- products in textbook order -----------------------------------------------------
    def _factor_tex(self, factor) -> str:
        if precedence_traditional(factor) < PRECEDENCE["Mul"]:
            return r"\left(%s\right)" % self._print(factor)
        return self._print(factor)

    def _product_tex(self, factors) -> str:
        factors = sorted(factors, key=lambda f: _factor_rank(f, self._joints))
        parts = [self._factor_tex(f) for f in factors]
        tex = ""
        for previous, part in zip([None] + factors[:-1], parts):
            if not tex:
                tex = part
            elif previous is not None and previous.is_Number and part[:1].isdigit():
                tex += r" \cdot " + part
            else:
                tex += " " + part
        return tex

    def _print_UnitText(self, expr):
        return unit_latex(expr.text)

    def _print_Add(self, expr, order=None):
        terms = _positive_first(self, expr)
        if terms is None:
            return super()._print_Add(expr, order)
        return super()._print_Add(sp.Add(*terms, evaluate=False), order="none")

    def _print_Mul(self, expr):
        units = [a for a in expr.args if isinstance(a, UnitText)]
        if units:   # a number and its unit: 1.5 \; N m
            rest = sp.Mul(*[a for a in expr.args if not isinstance(a, UnitText)])
            return self._print(rest) + UNIT_SPACE + unit_latex(units[0].text)
        if not expr.is_commutative or any(isinstance(a, AppliedUndef) for a in expr.args):
            return super()._print_Mul(expr)
        coeff, rest = expr.as_coeff_Mul()
        if coeff.is_negative:
            return "- " + self._print(-expr)
        numer, denom = [], []
        for factor in sp.Mul.make_args(rest):
            if factor.is_Pow and factor.exp.is_Number and factor.exp.is_negative:
                denom.append(factor.base ** -factor.exp)
            else:
                numer.append(factor)
        if coeff.is_Rational and not coeff.is_Integer:
            p, q = sp.Integer(coeff.p), sp.Integer(coeff.q)
        else:
            p, q = coeff, sp.Integer(1)
        if denom or (len(numer) == 1 and not numer[0].is_Add and q != 1):
            top = ([p] if p != 1 else []) + numer
            bottom = ([q] if q != 1 else []) + denom
            return r"\frac{%s}{%s}" % (self._product_tex(top) if top else "1",
                                        self._product_tex(bottom))
        lead = r"\frac{%s}{%s} " % (p, q) if q != 1 else ("" if p == 1 else self._print(p) + " ")
        if not numer:
            return lead.strip()
        return lead + self._product_tex(numer)

    def _print_Float(self, expr):
        return format_number(expr, times=r" \times ", power="10^{%d}")

    # -- display nodes --------------------------------------------------------------------
    def _print_MatMul(self, expr):
        negative, scalar, matrices = split_matmul(expr)
        parts = ["-"] if negative else []
        if scalar != 1:
            parts.append(self._factor_tex(scalar))
        for m in matrices:
            tex = self._print(m)
            if isinstance(m, (sp.MatAdd, CrossProduct)):
                tex = r"\left(%s\right)" % tex
            parts.append(tex)
        return " ".join(parts)

    def _print_MatAdd(self, expr):
        tex = ""
        for term in expr.args:
            term_tex = self._print(term)
            if tex and term_tex.startswith("- "):
                tex += " - " + term_tex[2:]
            elif tex:
                tex += " + " + term_tex
            else:
                tex = term_tex
        return tex

    def _print_Degrees(self, expr):
        return self._print(expr.value) + r"^{\circ}"

    def _print_Transpose(self, expr):
        arg = expr.arg
        tex = self._print(arg)
        if not (isinstance(arg, (sp.MatrixSymbol, sp.MatrixBase))):
            tex = r"\left(%s\right)" % tex
        return tex + "^{T}"

    def _print_CrossProduct(self, expr):
        def operand(node):
            tex = self._print(node)
            if isinstance(node, (sp.MatAdd, CrossProduct, sp.Add)):
                return r"\left(%s\right)" % tex
            return tex
        return operand(expr.left) + r" \times " + operand(expr.right)

    def _print_bool(self, expr):
        return r"\mathrm{%s}" % ("true" if expr else "false")

    _print_BooleanTrue = _print_bool
    _print_BooleanFalse = _print_bool


class UnicodePrinter(_SympyPrettyPrinter):
    """sympy's pretty printer (unicode) with the same names: θ₂, θ̇₂, c₂₃, m₁, I_xx1."""

    _default_settings = {**_SympyPrettyPrinter._default_settings, "joint_indices": {},
                         "use_unicode": True}

    def __init__(self, settings=None):
        super().__init__(settings)
        self._joints = dict(self._settings["joint_indices"])

    def _print_Symbol(self, e, bold_name=False):
        base, sub, dots = symbol_parts(e.name)
        modifier = {0: "", 1: "dot", 2: "ddot"}[dots]
        name = base + modifier + (f"_{sub}" if sub else "")
        return prettyForm(pretty_symbol(name, bold_name))

    _print_Dummy = _print_Symbol

    def _trig(self, e, letter):
        sub = _trig_subscript(e.args[0], self._joints)
        if sub is not None:
            return prettyForm(pretty_symbol(f"{letter}_{sub}"))
        # Built by hand: sympy would print the name through _print_Symbol ("cₒₛ").
        name = prettyForm(type(e).__name__)
        args = prettyForm(*self._print(e.args[0]).parens())
        form = prettyForm(*name.right(args), binding=prettyForm.FUNC)
        form.prettyFunc, form.prettyArgs = name, args
        return form

    def _print_UnitText(self, e):
        return prettyForm(unit_unicode(e.text))

    def _print_Add(self, expr, order=None):
        terms = _positive_first(self, expr)
        if terms is None:
            return super()._print_Add(expr, order)
        return super()._print_Add(sp.Add(*terms, evaluate=False), order="none")

    def _print_Mul(self, product):
        units = [a for a in product.args if isinstance(a, UnitText)]
        if units:   # a number and its unit: 1.5 N·m
            rest = self._print(sp.Mul(*[a for a in product.args if not isinstance(a, UnitText)]))
            return prettyForm(*rest.right(" " + unit_unicode(units[0].text)))
        if not product.is_commutative:
            return super()._print_Mul(product)
        factors = sorted(sp.Mul.make_args(product), key=lambda f: _factor_rank(f, self._joints))
        # order "none" makes sympy keep the textbook order given here.
        saved, self._settings["order"] = self._settings["order"], "none"
        try:
            return super()._print_Mul(sp.Mul(*factors, evaluate=False))
        finally:
            self._settings["order"] = saved

    def _print_cos(self, e):
        return self._trig(e, "c")

    def _print_sin(self, e):
        return self._trig(e, "s")

    def _print_sign(self, e):
        name = prettyForm("sgn")
        args = prettyForm(*self._print(e.args[0]).parens())
        form = prettyForm(*name.right(args), binding=prettyForm.FUNC)
        form.prettyFunc, form.prettyArgs = name, args
        return form

    def _print_Float(self, e):
        return prettyForm(format_number(e, times="·", power="10^%d"))

    def _print_CrossProduct(self, e):
        left, right = self._print(e.left), self._print(e.right)
        if isinstance(e.right, (sp.MatAdd, CrossProduct)):
            right = prettyForm(*right.parens())
        return prettyForm(*prettyForm(*left.right(" × ")).right(right))


def format_number(value, *, times: str, power: str, digits: int = 6) -> str:
    """A float with ``digits`` significant digits; powers of ten beyond 1e5 or below 1e-3.

    >>> format_number(7068583.47, times=" × ", power="10^%d")
    '7.06858 × 10^6'
    """
    number = float(value)
    if number == 0:
        return "0"
    if 1e-3 <= abs(number) < 1e5:
        return f"{number:.{digits}g}"
    mantissa, exponent = f"{number:.{digits - 1}e}".split("e")
    mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa}{times}{power % int(exponent)}"


def split_matmul(expr) -> tuple[bool, sp.Expr, list]:
    """(negative?, positive scalar factor, matrix factors) of an unevaluated MatMul."""
    scalars = [a for a in expr.args if not isinstance(a, (sp.MatrixBase, sp.MatrixExpr))]
    matrices = [a for a in expr.args if isinstance(a, (sp.MatrixBase, sp.MatrixExpr))]
    scalar = sp.Mul(*scalars)
    negative = scalar.could_extract_minus_sign()
    return negative, (-scalar if negative else scalar), matrices


def _joint_settings(joints) -> dict:
    if joints is None:
        return {}
    if isinstance(joints, Mapping):
        return {"joint_indices": dict(joints)}
    return {"joint_indices": joint_indices(joints)}


def latex(expr, *, joints=None) -> str:
    """LaTeX of ``expr``; ``joints`` is ``{symbol: "index"}`` or the ordered joint variables."""
    if isinstance(expr, bool):
        return LatexPrinter(_joint_settings(joints))._print_bool(expr)
    return LatexPrinter(_joint_settings(joints)).doprint(expr)


def unicode(expr, *, joints=None) -> str:
    """Terminal text of ``expr`` (multi-line for matrices), same notation as :func:`latex`."""
    if isinstance(expr, bool):
        return "true" if expr else "false"
    return UnicodePrinter(_joint_settings(joints)).doprint(expr)


def unicode_block(expr, *, joints=None) -> tuple[list[str], int]:
    """The terminal lines of ``expr`` and the index of its baseline (where ``=`` goes)."""
    if isinstance(expr, bool):
        return ["true" if expr else "false"], 0
    form = UnicodePrinter(_joint_settings(joints))._print(expr)
    return form.render(wrap_line=False).split("\n"), form.baseline
