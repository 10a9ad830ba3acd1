r"""Checking's findings in words: the sentence of each diagnosis, names of entries, and
one-line textbook notation for the terminal.

In: :class:`~robodyn.solvers.checking.diagnosis.Diagnosis` records, a language and a style
(``text``: terminal and JSON, terms as ``m₁ d̈₁``; ``latex``: Markdown documents, terms as
``$m_{1} \ddot{d}_{1}$``). The sentences are the ``feedback`` of the one catalog
(:mod:`robodyn.templates.messages`, ``templates/i18n/<lang>/checking.yaml``), filled by its
one ``<<name>>`` filler.

>>> from robodyn.solvers.checking.diagnosis import Diagnosis
>>> describe(Diagnosis("sign"), "en")
'the sign of the whole expression is wrong'
>>> escape_markdown("# <b>$x$</b>")
'\\# \\<b\\>\\$x\\$\\</b\\>'
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any, Mapping, Sequence

import sympy as sp
from sympy.printing.precedence import PRECEDENCE, precedence
from sympy.printing.pretty.pretty_symbology import pretty_symbol
from sympy.printing.str import StrPrinter

from robodyn.templates.messages import catalog, fill
from robodyn.templates.notation import joint_indices, latex
from robodyn.templates.notation_rules import factor_rank, symbol_parts, trig_subscript

if TYPE_CHECKING:  # only read here (and the checking package imports this module)
    from robodyn.solvers.checking.diagnosis import Diagnosis

__all__ = ["words", "describe", "describe_all", "entry_name", "result_name", "consistent_sentence",
           "line_text", "escape_markdown", "printable"]

_MARKDOWN_SPECIAL = re.compile(r"([\\`*_{}\[\]<>#$|~&])")
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")
# What GitHub-flavoured Markdown autolinks in plain text: a scheme's "://", "www." and an
# e-mail address; a backslash before the ":", the "." or the "@" renders the same character
# but no link can form.
_AUTOLINK = re.compile(r"(:)(?=//)|(?<=www)(\.)|(@)", re.IGNORECASE)


def words(lang: str) -> Mapping[str, Any]:
    """The prose of ``robodyn check`` in ``lang``: ``feedback`` sentences, ``verdicts``,
    ``feedback_document`` and ``check_table`` words."""
    return catalog(lang)


def printable(text: str) -> str:
    """Text for a terminal: control characters (escape sequences) shown as U+FFFD."""
    return _CONTROL.sub("\ufffd", text)


def escape_markdown(text: str) -> str:
    """Text as it reads, inert in Markdown, HTML and TeX math: no heading, tag, math or link
    (not even an autolink: ``https\\://``, ``www\\.``, ``ana\\@x.es``)."""
    text = _MARKDOWN_SPECIAL.sub(r"\\\1", " ".join(text.splitlines()))
    return _AUTOLINK.sub(lambda found: "\\" + found.group(0), text)


_NAMES = {"tau": ("τ", r"\tau"), "M": ("M", "M"), "C": ("C", "C"), "G": ("G", "G"),
          "center_of_mass": ("p_C", r"\mathbf{p}_C"), "inertia_com": ("I^C", r"\mathbf{I}^C")}


def entry_name(result: str, entry: tuple[int, ...], style: str = "text") -> str:
    """``M`` (1, 1) -> ``M_{1,1}``; ``inertia.1`` (1, 2) -> ``I^1_{1,2}``; ``tau`` (1,) -> ``τ_1``.
    ``style``: ``text`` (JSON), ``unicode`` (the terminal: ``M₁,₁``, ``G₂``, ``I¹₁,₂``, ``z_C``)
    or ``latex``."""
    root = result.removeprefix("numeric.")
    text, tex = _NAMES.get(root, (root, root))
    if root.startswith("inertia."):
        frame = root.split(".", 1)[1]
        text, tex = f"I^{frame}", rf"\mathbf{{I}}^{{{frame}}}"
    index = ",".join(str(i) for i in entry)
    if style == "unicode":
        if root == "center_of_mass" and len(entry) == 1 and 1 <= entry[0] <= 3:
            return f"{'xyz'[entry[0] - 1]}_C"
        from robodyn.templates.inline import latex_to_unicode
        shown = latex_to_unicode(tex) if root in _NAMES or root.startswith("inertia.") else text
        return shown + ",".join(str(i).translate(_SUBSCRIPT) for i in entry)
    return f"{text}_{{{index}}}" if style == "text" else f"{tex}_{{{index}}}"


# Results with one value per frame or link: their path's second part is part of the name.
_FRAMED = frozenset({"inertia", "center_of_mass_in", "T", "T0", "com0", "Jv", "Jw", "Jw_link"})
_WHOLE = {"mass": ("m", "m"), "tau": ("τ", r"\boldsymbol{\tau}"), "kinetic_energy": ("K", "K"),
          "potential_energy": ("U", "U")}


def result_name(path: str, style: str = "text") -> str | None:
    """The textbook name of an item path (``center_of_mass.3`` -> ``z_C``, ``M.1.1`` ->
    ``M₁,₁`` in ``unicode``, ``tau`` -> ``\boldsymbol{\tau}`` in ``latex``); None for a
    path without one (shown as the path)."""
    parts = path.removeprefix("numeric.").split(".")
    count = 2 if parts[0] in _FRAMED and len(parts) > 1 else 1
    base, entry = ".".join(parts[:count]), parts[count:]
    known = base in _NAMES or base in _WHOLE or base.startswith("inertia.")
    if not known or len(entry) > 2 or not all(p.isdigit() for p in entry):
        return None
    if entry:
        indices = tuple(int(p) for p in entry)
        if base == "center_of_mass" and len(indices) == 1 and 1 <= indices[0] <= 3:
            return f"{'xyz'[indices[0] - 1]}_C"
        return entry_name(base, indices, style)
    if base in _WHOLE:
        text, tex = _WHOLE[base]
    elif base.startswith("inertia."):
        frame = base.split(".", 1)[1]
        text, tex = f"I^{frame}", rf"\mathbf{{I}}^{{{frame}}}"
    else:
        text, tex = _NAMES[base]
    if style == "latex":
        return tex
    if style == "unicode":
        from robodyn.templates.inline import latex_to_unicode
        return latex_to_unicode(tex)
    return text


_SHORT_ANSWER = 40   # characters of an earlier answer quoted in a one-line remark


def consistent_sentence(pairs: Sequence[tuple[str, str]], lang: str = "es", style: str = "text",
                        parsed: Mapping[str, Any] | None = None, joints: Sequence = (),
                        escape=None) -> str:
    """"consistent with your z_C = h/3": a follow-through answer's earlier answers, each as
    its name and the student's answer in notation (``parsed``: item path -> the parsed
    answer, when it was kept; otherwise the answer as written, escaped by ``escape``)."""
    sentences = words(lang)["feedback"]
    indices = joint_indices(joints)
    escape = escape or (escape_markdown if style == "latex" else printable)
    shown = []
    for path, written in pairs:
        value = (parsed or {}).get(path)
        name = result_name(path, "latex" if style == "latex" else "unicode")
        if style == "latex" and name and value is not None:   # one formula: $z_C = \frac{h}{3}$
            left, right = f"${name}", f"{latex(value, joints=indices)}$"
        elif style == "latex":
            left = f"${name}$" if name else escape(path)
            right = f"${latex(value, joints=indices)}$" if value is not None else escape(written)
        else:
            left = name or printable(path)
            right = line_text(value, indices) if value is not None else printable(" ".join(written.split()))
            if len(right) > _SHORT_ANSWER:   # one line of a table: a long answer is named only
                shown.append(left)
                continue
        shown.append(fill(sentences["consistent_pair"], {"name": left, "answer": right}))
    listed = shown[0] if len(shown) == 1 else fill(sentences["consistent_last"], {
        "first": sentences["consistent_join"].join(shown[:-1]), "last": shown[-1]})
    return fill(sentences["consistent_with"], {"answers": listed})


def _format(value: Any, style: str, joints: Mapping, escape=escape_markdown) -> str:
    plain = style != "latex"
    if isinstance(value, sp.Rational) and not value.is_Integer and _decimal(value):
        return _decimal(value) if plain else f"${_decimal(value)}$"
    if isinstance(value, (sp.Basic, sp.MatrixBase)):
        return line_text(value, joints) if plain else f"${latex(value, joints=joints)}$"
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value) if plain else escape(str(value))


def describe(diagnosis: Diagnosis, lang: str = "es", style: str = "text", joints: Sequence = (),
             escape=escape_markdown) -> str:
    """The sentence of one diagnosis; ``style`` is ``text`` (JSON), ``unicode`` (the terminal:
    entries named ``M₁,₁``) or ``latex`` (documents with ``$...$`` math; plain strings, which
    may come from the student, are escaped by ``escape``, Markdown's by default)."""
    sentences = words(lang)["feedback"]
    indices = joint_indices(joints)
    values = {name: _format(value, style, indices, escape) for name, value in diagnosis.data.items()}
    if diagnosis.terms:
        values["term"] = _format(diagnosis.terms[0], style, indices, escape)
    text = fill(sentences[diagnosis.kind], values)
    if diagnosis.entry:
        name = entry_name(diagnosis.data.get("result", ""), diagnosis.entry, style)
        name = name if style != "latex" else f"${name}$"
        text = fill(sentences["entry"], {"name": name, "text": text})
    return text


def describe_all(diagnoses: Sequence[Diagnosis], lang: str = "es", style: str = "text",
                 joints: Sequence = ()) -> str:
    return "; ".join(describe(d, lang, style, joints) for d in diagnoses)


# --------------------------------------------------------------------------- one-line notation

_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
_SUBSCRIPT = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def _decimal(value: sp.Rational) -> str | None:
    """A rational whose denominator is a power of ten, as the decimal a student wrote."""
    q = int(value.q)
    digits = len(str(q)) - 1
    if q != 10 ** digits or digits == 0:
        return None
    sign, p = ("-" if value.p < 0 else ""), abs(int(value.p))
    whole, fraction = divmod(p, q)
    return f"{sign}{whole}.{str(fraction).rjust(digits, '0').rstrip('0')}"


class _LinePrinter(StrPrinter):
    """One-line textbook notation for terminal feedback: m₁ d̈₁, g m₃ (L₃ + l₃) c₂, R²/20."""

    def __init__(self, joints: Mapping[sp.Symbol, str]):
        super().__init__({"order": "none"})
        self._joints = joints

    def _print_Symbol(self, e):
        base, sub, dots = symbol_parts(e.name)
        text = pretty_symbol(base + {0: "", 1: "dot", 2: "ddot"}[dots])
        # digits have unicode subscripts; a mixed one (I_xx1) stays legible as _xx1
        return text + (sub.translate(_SUBSCRIPT) if sub.isdigit() else f"_{sub}" if sub else "")

    def _print_Rational(self, e):
        return _decimal(e) or f"{e.p}/{e.q}"

    def _trig(self, e, letter):
        sub = trig_subscript(e.args[0], self._joints)
        if sub is not None:
            return pretty_symbol(f"{letter}_{sub}")
        return f"{type(e).__name__}({self._print(e.args[0])})"

    def _print_sin(self, e):
        return self._trig(e, "s")

    def _print_cos(self, e):
        return self._trig(e, "c")

    def _print_Pow(self, e, rational=False):
        if e.exp.is_Integer and e.exp > 1:
            return self.parenthesize(e.base, PRECEDENCE["Pow"], strict=True) + str(e.exp).translate(_SUPERSCRIPT)
        if e.exp == sp.S.Half:
            return f"√({self._print(e.base)})"
        return super()._print_Pow(e, rational)

    def _print_Mul(self, e):
        coefficient, rest = e.as_coeff_Mul()
        sign = "-" if coefficient < 0 else ""
        coefficient = abs(coefficient)
        numerator, denominator = [], []
        for factor in sorted(sp.Mul.make_args(rest), key=lambda f: factor_rank(f, self._joints)):
            base, exponent = factor.as_base_exp()
            if exponent.is_Number and exponent < 0:
                denominator.append(base ** -exponent)
            elif factor != 1:
                numerator.append(factor)
        parts = [self.parenthesize(f, PRECEDENCE["Mul"], strict=False) for f in numerator]
        if coefficient != 1 or not parts:
            parts.insert(0, self._print(coefficient))
        text = " ".join(parts)
        if denominator:
            below = " ".join(self.parenthesize(f, PRECEDENCE["Mul"], strict=False) for f in denominator)
            text += "/" + (below if len(denominator) == 1 and precedence(denominator[0]) >= PRECEDENCE["Pow"]
                           else f"({below})")
        return sign + text

    def _print_ImmutableDenseMatrix(self, e):
        rows = ["[" + ", ".join(self._print(x) for x in e.row(i)) + "]" for i in range(e.rows)]
        return "[" + ", ".join(rows) + "]"

    _print_MutableDenseMatrix = _print_ImmutableDenseMatrix


def line_text(expr: Any, joints: Mapping[sp.Symbol, str] | None = None) -> str:
    """One line of textbook notation (``m₁ d̈₁``) for terminal and JSON feedback."""
    return _LinePrinter(joints or {}).doprint(expr)
