"""Printing each sub-expression once: the memo behind robodyn's printers (:mod:`.notation`).

sympy's printers print a sub-expression again wherever it occurs, and robodyn's line
breakers (:mod:`.layout`, :mod:`.text_wrap`) print a whole form and then each of its pieces
again. sympy expressions are immutable and hashable, so a printer keeps what it printed:

- :class:`LatexMemo`: the LaTeX of ``(expression, is it a term of the sum around it)``;
- :class:`PrettyMemo`: the terminal form of ``(expression, term order)``, handed out as a
  copy (sympy adjusts the baseline of forms it is given);
- both: the ordered terms of a sum, once per sum and order;
- :func:`pretty_product`: sympy's pretty product without its import of
  ``sympy.physics.units``.

A memo lives as long as its printer: one exercise's render (see ``rendering.py`` and
``blocks.py``). The printed text is the same as without it, byte for byte.
"""

from __future__ import annotations

import copy
import math

import sympy as sp
from sympy.printing.pretty.stringpict import prettyForm

from robodyn.templates.notation_rules import sign_absorbed

__all__ = ["LatexMemo", "PrettyMemo", "pretty_product"]


class _OrderedTermsMemo:
    """The ordered terms of a sum, found once per sum and order (sympy sorts them anew on
    every call, and a sum is ordered again by each line-breaking step that looks at it)."""

    def _start_memo(self) -> None:
        self._memo: dict[tuple, object] = {}
        self._ordered_terms: dict[tuple, tuple] = {}

    def _as_ordered_terms(self, expr, order=None):
        order = order or self.order
        key = (expr, order)
        terms = self._ordered_terms.get(key)
        if terms is None:
            terms = self._ordered_terms[key] = tuple(super()._as_ordered_terms(expr, order))
        return list(terms)


class LatexMemo(_OrderedTermsMemo):
    """For the LaTeX printer, where a product that would take its minus into a sum
    (:func:`~robodyn.templates.notation_rules.sign_absorbed`) keeps it when it is a term of
    the innermost sum being printed (``self._sum_terms[-1]``). Such a product's print, and
    the print of anything around it up to that sum, depends on where it is printed."""

    def _start_memo(self) -> None:
        super()._start_memo()
        self._consulted = math.inf      # the shallowest sum that a print so far depended on

    def _print(self, expr, **kwargs):
        """The LaTeX of ``(expr, is it a term of the enclosing sum)``, printed once; not
        kept when a product inside ``expr`` depended on a sum around ``expr``."""
        if kwargs or not isinstance(expr, sp.Basic):
            return super()._print(expr, **kwargs)
        depth = len(self._sum_terms)
        term = False
        if isinstance(expr, sp.Mul) and expr.is_commutative and sign_absorbed(expr) is not None:
            term = self._is_sum_term(expr)
            self._consulted = min(self._consulted, depth)    # noted for the prints around
        key = (expr, term)
        try:
            return self._memo[key]
        except KeyError:
            pass
        except TypeError:       # an unhashable (mutable) matrix
            return super()._print(expr)
        around, self._consulted = self._consulted, math.inf
        try:
            tex = super()._print(expr)
        finally:
            inside, self._consulted = self._consulted, min(around, self._consulted)
        if inside > depth:
            self._memo[key] = tex
        return tex

    def _is_sum_term(self, expr) -> bool:
        """Whether ``expr`` is (this very object) a term of the innermost sum being printed."""
        return bool(self._sum_terms) and any(expr is term for term in self._sum_terms[-1])


class PrettyMemo(_OrderedTermsMemo):
    """For the terminal printer, whose prints depend only on the term order it is in."""

    def _print(self, expr, **kwargs):
        """The form of ``(expr, order)``, printed once; each caller gets its own copy."""
        if kwargs or not isinstance(expr, sp.Basic):
            return super()._print(expr, **kwargs)
        key = (expr, self._settings["order"])
        try:
            form = self._memo.get(key)
        except TypeError:       # an unhashable (mutable) matrix
            return super()._print(expr)
        if form is None:
            form = self._memo[key] = super()._print(expr)
        return _copied(form)


def _copied(form):
    if not isinstance(form, prettyForm):
        return form
    clone = copy.copy(form)
    clone.picture = list(form.picture)
    return clone


def pretty_product(printer, product) -> prettyForm:
    """sympy's pretty product of factors in the order given (numerator over denominator),
    without its step that moves physical quantities last: that step imports
    sympy.physics.units (0.1-0.7 s), and robodyn's units are UnitText."""
    args = product.args
    if args[0] is sp.S.One or any(isinstance(arg, sp.Number) for arg in args[1:]):
        forms = [printer._print(arg) for arg in args]
        # prettyForm.__mul__ absorbs a leading -1, as in sympy's own printer
        negative_one = forms[0] == "-1"
        if negative_one:
            forms[0] = prettyForm("1", 0, 0)
        form = prettyForm.__mul__(*forms)
        if negative_one:
            form = prettyForm("-" + form.s, form.baseline, form.binding)
        return form
    numerator, denominator = [], []
    for item in args:
        if item.is_commutative and item.is_Pow and item.exp.is_Rational and item.exp.is_negative:
            denominator.append(sp.Pow(item.base, -item.exp, evaluate=bool(item.exp == -1)))
        elif item.is_Rational and item is not sp.S.Infinity:
            if item.p != 1:
                numerator.append(sp.Rational(item.p))
            if item.q != 1:
                denominator.append(sp.Rational(item.q))
        else:
            numerator.append(item)
    top = [printer._print(item) for item in numerator]
    bottom = [printer._print(item) for item in denominator]
    if not bottom:
        return prettyForm.__mul__(*top)
    if not top:
        top.append(printer._print(sp.S.One))
    return prettyForm.__mul__(*top) / prettyForm.__mul__(*bottom)
