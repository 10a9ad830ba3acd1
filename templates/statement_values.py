r"""A student's numbers in a statement: placeholders and the data line.

In: a statement text and the exercise's variant spec (with the student's ``drawn`` values).
Out: text for the renderers, which escape it per format like any statement.

- :func:`fill_placeholders`: ``{R}`` -> ``95 mm`` (as math, ``$95\;\text{mm}$``, so a unit
  such as kg/m^3 typesets) for the names of varied parameters only,
  and only outside ``$...$`` math; any other ``{...}`` (``{fig:label}``, ``\{1\}``) is left
  alone. Without drawn values (a plain render) the placeholder shows the symbol, in math.
- :func:`data_line`: ``Datos: $R = 95\;\text{mm}$, $h = 120\;\text{mm}$`` (``Data:`` in
  English), every varied parameter in the file's order; names in the textbook notation, units
  with :func:`~robodyn.templates.units_text.unit_latex`.

>>> fill_placeholders("radio {R}, $\\{1\\}$ y {fig:cone}", {"R": "95 mm"})
'radio 95 mm, $\\{1\\}$ y {fig:cone}'
"""

from __future__ import annotations

import re
from typing import Mapping

import sympy as sp

from robodyn.templates.inline import split_math
from robodyn.templates.messages import catalog
from robodyn.templates.notation import latex
from robodyn.templates.units_text import UNIT_SPACE, unit_latex

__all__ = ["fill_placeholders", "data_line", "statement_with_values"]

_PLACEHOLDER = re.compile(r"(?<!\\)\{([A-Za-z_][A-Za-z0-9_]*)\}")


def fill_placeholders(text: str, values: Mapping[str, str]) -> str:
    """Replace ``{name}`` outside math by ``values[name]`` (names not in ``values`` are kept)."""
    def replace(found: re.Match) -> str:
        return values.get(found.group(1), found.group(0))
    parts = []
    for is_math, piece in split_math(text):
        parts.append(f"${piece}$" if is_math else _PLACEHOLDER.sub(replace, piece))
    return "".join(parts)


def _value_latex(choice) -> str:
    from robodyn.solvers.variants.quantities import number_text
    number = number_text(choice.value)
    return f"{number}{UNIT_SPACE}{unit_latex(choice.unit)}" if choice.unit else number


def data_line(spec, lang: str) -> str:
    """The line under the statement (empty without drawn values)."""
    if spec is None or not spec.drawn:
        return ""
    word = catalog(lang)["document"]["data_line"]
    entries = [f"${latex(sp.Symbol(name))} = {_value_latex(choice)}$" for name, choice in spec.drawn]
    return f"{word}: " + ", ".join(entries) + "."


def statement_with_values(text: str, spec, lang: str) -> str:
    """The statement with its placeholders filled and the data line as its last paragraph."""
    if spec is None:
        return text
    if not spec.drawn:
        symbolic = {name: f"${latex(sp.Symbol(name))}$" for name in spec.names}
        return fill_placeholders(text, symbolic)
    filled = fill_placeholders(text, {name: f"${_value_latex(choice)}$" for name, choice in spec.drawn})
    return f"{filled.rstrip()}\n\n{data_line(spec, lang)}"
