r"""Units as a document writes them: ``g*mm^2`` -> ``\text{g}\,\text{mm}^{2}`` or ``g·mm²``.

In: a unit string of :mod:`robodyn.solvers.expressions.units` (from a solver's step data or
``numeric_units``; it names only known base units, but it comes from an exercise file, so
only its letters, digits and operators are kept). Out: LaTeX for the math of every
document format, and terminal text.

>>> unit_latex("kg*m^2/s"), unit_unicode("kg*m^2/s"), unit_unicode("N*mm")
('\\text{kg}\\,\\text{m}^{2}/\\text{s}', 'kg·m²/s', 'N·mm')
"""

from __future__ import annotations

import re

import sympy as sp

__all__ = ["unit_latex", "unit_unicode", "UNIT_SPACE", "UnitText", "uniform_unit",
           "with_units"]

#: the space between a number and its unit in LaTeX
UNIT_SPACE = r"\;"
_TOKEN = re.compile(r"([A-Za-z]+)(?:\s*(?:\^|\*\*)\s*(-?\d+)|([²³]))?|([*·./])")
_SUPERSCRIPT = dict(zip("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"))


def _factors(text: str) -> list[tuple[str, str, str]]:
    """``[(separator, name, power)]``: the separator before each base unit ("" first)."""
    factors, separator = [], ""
    for name, power, superscript, operator in _TOKEN.findall(text):
        if operator:
            separator = "/" if operator == "/" else "*"
            continue
        power = power or {"²": "2", "³": "3"}.get(superscript, "")
        factors.append((separator, name, "" if power == "1" else power))
        separator = "*"
    return factors


def unit_latex(text: str) -> str:
    """The LaTeX of a unit; ``"1"`` (dimensionless) and ``""`` give ``""``."""
    tex = ""
    for separator, name, power in _factors(text):
        if tex:
            tex += "/" if separator == "/" else r"\,"
        tex += r"\text{%s}" % name + (f"^{{{power}}}" if power else "")
    return tex


def unit_unicode(text: str) -> str:
    """The terminal text of a unit: ``kg·m²``."""
    out = ""
    for separator, name, power in _factors(text):
        if out:
            out += "/" if separator == "/" else "·"
        out += name + "".join(_SUPERSCRIPT[ch] for ch in power)
    return out


class UnitText(sp.AtomicExpr):
    """A unit as a factor of a displayed number (the entries of a matrix whose entries have
    different units); the printers write it after the number, upright."""

    is_commutative = True

    def __new__(cls, text: str):
        atom = super().__new__(cls)
        atom.text = text
        return atom

    def _hashable_content(self):
        return (self.text,)


def _flat(units) -> list[str]:
    if isinstance(units, str):
        return [units]
    return [unit for inner in units for unit in _flat(inner)]


def uniform_unit(units) -> str | None:
    """The one unit of a result whose entries all have it (``"kg*m^2"``), else None."""
    found = set(_flat(units)) if units else set()
    return found.pop() if len(found) == 1 else None


def with_units(value, units):
    """A matrix whose entries each carry their unit (``1.5 N·m``, ``0.3 N``); zeros bare."""
    flat = _flat(units)
    if not isinstance(value, sp.MatrixBase) or len(flat) != len(value):
        return value
    entries = [entry if entry == 0 or unit in ("", "1")
               else sp.Mul(entry, UnitText(unit), evaluate=False)
               for entry, unit in zip(value, flat)]
    return sp.ImmutableMatrix(value.rows, value.cols, entries)
