"""Terminal text that fits the terminal: long formulas broken at their top-level + and −.

In: sympy forms (expressions, matrices, display nodes) and the printer of :mod:`.notation`,
or one-line text; the number of columns (:func:`text_columns`: the terminal's width, 100
when the output is not a terminal). Out: lines no wider than that, wherever a break exists.

- :class:`FormBreaker` breaks a 2-D (pretty-printed) form: a sum at its top-level + and −
  (each line a whole term), a product at the sum inside it, a matrix product between its
  factors; a matrix too wide for the line is shown with named entries (α₁₁ ...), each
  entry then given below the equation and broken the same way;
- :func:`wrap_linear` breaks one line of text (a CSE assignment, a sentence) at its
  outermost + or −, else at a space.
"""

from __future__ import annotations

import functools
import shutil
import textwrap
import unicodedata

import sympy as sp
from sympy.printing.pretty.stringpict import prettyForm

from robodyn.solvers.unevaluated import CrossProduct
from robodyn.templates.layout import EntryNamer, named_entries
from robodyn.templates.notation import UnicodePrinter, split_matmul
from robodyn.templates.notation_rules import positive_first

__all__ = ["DEFAULT_COLUMNS", "CONTINUATION", "text_columns", "visible_width", "FormBreaker",
           "wrap_linear", "wrap_prose"]

DEFAULT_COLUMNS = 100
CONTINUATION = 4          # how much further a continuation line starts
_NARROWEST = 40           # below this a terminal is treated as 40 columns wide


def text_columns() -> int:
    """The terminal's width (``shutil.get_terminal_size``, which honours ``COLUMNS``), or
    100 columns when the output is not a terminal."""
    return max(shutil.get_terminal_size((DEFAULT_COLUMNS, 24)).columns, _NARROWEST)


def visible_width(text: str) -> int:
    """Columns a line takes on the terminal (combining dots take none)."""
    return sum(0 if unicodedata.combining(ch) else 1 for ch in text)


@functools.lru_cache(maxsize=8192)
def _line_width(line: str) -> int:
    """:func:`visible_width` of one line of a form, kept: the breaker measures a form and
    then its pieces, whose lines are the same strings again."""
    return visible_width(line)


def _form_width(form: prettyForm) -> int:
    return max((_line_width(line) for line in form.picture), default=0)


def _beside(*forms) -> prettyForm:
    parts = [prettyForm(f) if isinstance(f, str) else f for f in forms]
    return prettyForm(*parts[0].right(*parts[1:]))


def _is_sum(node) -> bool:
    return isinstance(node, (sp.Add, sp.MatAdd))


def _negative(node) -> bool:
    if isinstance(node, sp.MatMul):
        return split_matmul(node)[0]
    return isinstance(node, sp.Expr) and not isinstance(node, sp.MatrixExpr) \
        and node.could_extract_minus_sign()


def _negated(node):
    if isinstance(node, sp.MatMul):
        _, scalar, matrices = split_matmul(node)
        return sp.MatMul(*([scalar] if scalar != 1 else []), *matrices, evaluate=False)
    return -node


class FormBreaker:
    """Breaks forms into lines of at most ``width`` columns; ``definitions`` collects the
    entries of matrices shown by name, ``(name, value)``, in order."""

    def __init__(self, printer: UnicodePrinter, namer: EntryNamer, width: int,
                 known: dict | None = None):
        self.printer = printer
        self.namer = namer
        self.width = width
        self.definitions: list[tuple[sp.Symbol, sp.Expr]] = []
        # matrices named before (in this exercise): shown by the same names, not defined again
        self.known = {} if known is None else known

    def form(self, node) -> prettyForm:
        return self.printer._print(node)

    def lines(self, node, width: int | None = None) -> list[prettyForm]:
        """The lines of ``node``: one form when it fits, else its broken pieces."""
        width = self.width if width is None else width
        whole = self.form(node)
        if _form_width(whole) <= width:
            return [whole]
        if isinstance(node, sp.MatrixBase):
            return [self.form(self.named(node))]
        if isinstance(node, sp.Transpose) and isinstance(node.arg, sp.MatrixBase):
            return [self.form(sp.Transpose(self.named(node.arg)))]
        if _is_sum(node):
            return self.sum_lines(node, width)
        if isinstance(node, sp.MatMul):
            negative, scalar, matrices = split_matmul(node)
            parts = ([(scalar, scalar.is_Add)] if scalar != 1 else []) + [
                (m, isinstance(m, (sp.MatAdd, CrossProduct))) for m in matrices]
            return self.packed(parts, "⋅", width, "-" if negative else "")
        if isinstance(node, CrossProduct):
            parts = [(side, isinstance(side, (sp.MatAdd, CrossProduct, sp.Add)))
                     for side in (node.left, node.right)]
            return self.packed(parts, " × ", width)
        if isinstance(node, sp.Mul) and node.is_commutative and any(f.is_Add for f in node.args):
            return self.product_lines(node, width)
        return [whole]

    def parenthesised(self, node, width: int) -> list[prettyForm]:
        inner = self.lines(node, width - 2)
        if len(inner) == 1:
            return [prettyForm(*inner[0].parens())]
        return [_beside("(", inner[0]), *inner[1:-1], _beside(inner[-1], ")")]

    def packed(self, parts, glue: str, width: int, sign: str = "") -> list[prettyForm]:
        """Parts ``(node, parenthesised?)`` side by side with ``glue``, a new line when full."""
        lines: list[prettyForm] = []
        for node, parens in parts:
            pieces = self.parenthesised(node, width) if parens else self.lines(node, width)
            for piece in pieces:
                if lines and _form_width(lines[-1]) + len(glue) + _form_width(piece) <= width:
                    lines[-1] = _beside(lines[-1], glue, piece)
                else:
                    lines.append(piece)
        if sign and lines:
            lines[0] = _beside(sign, lines[0])
        return lines

    def sum_lines(self, node, width: int) -> list[prettyForm]:
        if isinstance(node, sp.MatAdd):   # a display sum keeps the order it was written in
            terms = list(node.args)
        else:                             # the printer's order: positive terms first
            terms = positive_first(self.printer, node) or self.printer._as_ordered_terms(node)
        lines: list[prettyForm] = []
        for index, term in enumerate(terms):
            negative = _negative(term)
            if negative:
                term = _negated(term)
            sign = "- " if negative else ("+ " if index else "")
            pieces = self.parenthesised(term, width - 2) if _is_sum(term) \
                else self.lines(term, width - 2)
            pieces = [_beside(sign, pieces[0]), *pieces[1:]] if sign else pieces
            for piece in pieces:
                if lines and _form_width(lines[-1]) + 1 + _form_width(piece) <= width:
                    lines[-1] = _beside(lines[-1], " ", piece)
                else:
                    lines.append(piece)
        return lines

    def product_lines(self, node, width: int) -> list[prettyForm]:
        """A product with a sum too long for the line: the other factors, then the sum
        broken inside its parentheses."""
        sign = ""
        if node.could_extract_minus_sign():
            node, sign = -node, "-"
        sums = [f for f in sp.Mul.make_args(node) if f.is_Add]
        longest = max(sums, key=lambda f: _form_width(self.form(f)))
        rest = sp.Mul(*[f for f in sp.Mul.make_args(node) if f is not longest])
        head = self.form(rest) if rest != 1 else None
        room = width - len(sign) - (_form_width(head) + 1 if head is not None else 0)
        inner = self.parenthesised(longest, max(room, width // 2))
        first = inner[0] if head is None else _beside(head, "⋅", inner[0])
        first = _beside(sign, first) if sign else first
        return [first, *inner[1:]]

    def named(self, matrix: sp.MatrixBase) -> sp.ImmutableMatrix:
        """The matrix with its nonzero entries named (α₁₁ ...), their values kept aside;
        a matrix named before keeps its names."""
        key = sp.ImmutableMatrix(matrix)
        if key in self.known:
            return self.known[key]
        self.known[key], named = named_entries(matrix, self.namer.next())
        self.definitions += named
        return self.known[key]


def rendered(form: prettyForm) -> tuple[list[str], int]:
    """A form's lines and the index of its baseline."""
    return form.render(wrap_line=False).split("\n"), form.baseline


def _break_at(text: str, limit: int) -> int | None:
    """Where to break ``text`` so that its first part takes at most ``limit`` columns: before
    the outermost `` + `` / `` - `` (the rightmost of them), else at the last space."""
    depth, columns = 0, 0
    best: tuple[int, int] | None = None      # (depth, -index)
    space = None
    for index, ch in enumerate(text):
        if columns > limit:
            break
        if ch in "([{⎛⎡":
            depth += 1
        elif ch in ")]}⎞⎤":
            depth -= 1
        if index and ch in "+-−" and text[index - 1] == " " and text[index + 1:index + 2] == " ":
            if best is None or (depth, -index) <= best:
                best = (depth, -index)
        if ch == " " and index:
            space = index
        columns += 0 if unicodedata.combining(ch) else 1
    if columns <= limit:
        return None
    if best is not None:
        return -best[1]
    return space


def wrap_linear(text: str, width: int, indent: str = "") -> list[str]:
    """One line of text in lines of at most ``width`` columns; continuation lines start
    with ``indent`` and a sign (a break before a + or −) or the next word."""
    lines = []
    first = True
    while True:
        room = width - (0 if first else visible_width(indent))
        cut = _break_at(text, room)
        if cut is None or cut <= 0:
            lines.append(text if first else indent + text)
            return lines
        lines.append(text[:cut].rstrip() if first else indent + text[:cut].rstrip())
        text = text[cut:].lstrip()
        first = False


def wrap_prose(text: str, width: int) -> str:
    """Paragraphs (and lines) of prose filled to ``width`` columns; lines that fit stay."""
    out = []
    for line in text.split("\n"):
        if visible_width(line) <= width:
            out.append(line)
        else:
            out.append(textwrap.fill(line, width=width, break_long_words=False,
                                     break_on_hyphens=False))
    return "\n".join(out)
