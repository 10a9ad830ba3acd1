"""Textbook notation for sympy objects: the one LaTeX printer and a unicode printer.

In: sympy expressions, matrices and the display nodes of :mod:`robodyn.solvers.unevaluated`;
the joint variables of the robot (``{theta2: "2", ...}``) so that ``cos(theta2 + theta3)``
prints as ``c_{23}``. Out: LaTeX strings (``latex``) or terminal text (``unicode``).

Symbol names follow one rule (:func:`~robodyn.templates.notation_rules.symbol_parts`): a ``_dot``/``_ddot`` suffix is a time
derivative; a Greek name or a single leading letter is the base; the rest is the subscript
(``theta2`` -> θ₂, ``Ixx1`` -> I_{xx1}, ``Le`` -> L_e, ``m1`` -> m₁).

>>> import sympy as sp
>>> t2, t3 = sp.symbols("theta2 theta3")
>>> latex(sp.cos(t2 + t3) * sp.Symbol("theta2_dot"), joints={t2: "2", t3: "3"})
'c_{23} \\\\dot{\\\\theta}_{2}'
"""

from __future__ import annotations

from typing import Mapping

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter as _SympyLatexPrinter
from sympy.printing.precedence import PRECEDENCE, precedence_traditional
from sympy.printing.pretty.pretty import PrettyPrinter as _SympyPrettyPrinter
from sympy.printing.pretty.pretty_symbology import pretty_symbol
from sympy.printing.pretty.stringpict import prettyForm

from robodyn.solvers.exercise.abbreviations import joint_indices
from robodyn.solvers.expressions.greek import GREEK
from robodyn.solvers.unevaluated import CrossProduct
from robodyn.templates.printer_memo import LatexMemo, PrettyMemo, pretty_product
from robodyn.templates.notation_rules import (
    factor_rank, positive_first, sign_absorbed, symbol_latex, symbol_parts, trig_subscript,
)
from robodyn.templates.units_text import UNIT_SPACE, UnitText, unit_latex, unit_unicode

__all__ = [
    "LatexPrinter", "UnicodePrinter", "latex", "unicode", "symbol_parts", "symbol_latex",
    "joint_indices", "unicode_block", "GREEK",
]

class LatexPrinter(LatexMemo, _SympyLatexPrinter):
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
        self._sum_terms: list[tuple] = []     # the terms of the sums being printed
        self._start_memo()

    # -- symbols and functions ---------------------------------------------------------
    def _print_Symbol(self, expr, style="plain"):
        return symbol_latex(expr.name, bold=style == "bold")

    _print_Dummy = _print_Symbol

    def _print_MatrixSymbol(self, expr):
        rows, cols = expr.shape
        return symbol_latex(expr.name, bold=cols == 1 and rows != 1)

    def _trig(self, expr, letter: str, exp=None):
        sub = trig_subscript(expr.args[0], self._joints)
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
        factors = sorted(factors, key=lambda f: factor_rank(f, self._joints))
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
        terms = positive_first(self, expr)
        if terms is not None:
            expr, order = sp.Add(*terms, evaluate=False), "none"
        self._sum_terms.append(expr.args)
        try:
            return super()._print_Add(expr, order)
        finally:
            self._sum_terms.pop()

    def parenthesize(self, item, level, is_neg=False, strict=False):
        # an integrand or a base that takes its minus into a sum needs no parentheses:
        # \int \pi \rho (b - a) dz, not \int (- \pi \rho (a - b)) dz
        absorbed = sign_absorbed(item) if isinstance(item, sp.Mul) and item.is_commutative else None
        if absorbed is not None:
            return super().parenthesize(absorbed, level, is_neg=False, strict=strict)
        return super().parenthesize(item, level, is_neg=is_neg, strict=strict)

    def _print_Mul(self, expr):
        units = [a for a in expr.args if isinstance(a, UnitText)]
        if units:   # a number and its unit: 1.5 \; N m
            rest = sp.Mul(*[a for a in expr.args if not isinstance(a, UnitText)])
            return self._print(rest) + UNIT_SPACE + unit_latex(units[0].text)
        if not expr.is_commutative or any(isinstance(a, AppliedUndef) for a in expr.args):
            return super()._print_Mul(expr)
        # a term of a sum keeps its minus ("x - 2 (a - b)"); anywhere else it goes into a sum
        absorbed = sign_absorbed(expr)
        if absorbed is not None and not self._is_sum_term(expr):
            return self._print_Mul(absorbed)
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


class UnicodePrinter(PrettyMemo, _SympyPrettyPrinter):
    """sympy's pretty printer (unicode) with the same names: θ₂, θ̇₂, c₂₃, m₁, I_xx1."""

    _default_settings = {**_SympyPrettyPrinter._default_settings, "joint_indices": {},
                         "use_unicode": True}

    def __init__(self, settings=None):
        super().__init__(settings)
        self._joints = dict(self._settings["joint_indices"])
        self._sum_order = self._settings["order"]
        self._start_memo()

    def _print_Symbol(self, e, bold_name=False):
        base, sub, dots = symbol_parts(e.name)
        modifier = {0: "", 1: "dot", 2: "ddot"}[dots]
        name = base + modifier + (f"_{sub}" if sub else "")
        return prettyForm(pretty_symbol(name, bold_name))

    _print_Dummy = _print_Symbol

    def _trig(self, e, letter):
        sub = trig_subscript(e.args[0], self._joints)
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
        # a sum inside a product orders its terms as LaTeX does, not in the product's "none"
        saved, self._settings["order"] = self._settings["order"], self._sum_order
        try:
            terms = positive_first(self, expr)
            if terms is None:
                return super()._print_Add(expr, order)
            return super()._print_Add(sp.Add(*terms, evaluate=False), order="none")
        finally:
            self._settings["order"] = saved

    def _print_Mul(self, product):
        units = [a for a in product.args if isinstance(a, UnitText)]
        if units:   # a number and its unit: 1.5 N·m
            rest = self._print(sp.Mul(*[a for a in product.args if not isinstance(a, UnitText)]))
            return prettyForm(*rest.right(" " + unit_unicode(units[0].text)))
        if not product.is_commutative:
            return super()._print_Mul(product)
        # sympy's sums print their terms without the minus, so this is never a term's
        absorbed = sign_absorbed(product)
        if absorbed is not None:
            return self._print_Mul(absorbed)
        factors = sorted(sp.Mul.make_args(product), key=lambda f: factor_rank(f, self._joints))
        # order "none" keeps the textbook order given here in the factors' own prints.
        saved, self._settings["order"] = self._settings["order"], "none"
        try:
            return pretty_product(self, sp.Mul(*factors, evaluate=False))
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
