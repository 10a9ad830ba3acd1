r"""Line breaking for displayed math: sympy forms -> rows of an ``aligned`` environment.

In: a sympy form (expression, matrix or display node), the printer, and the width left on
the line (in *units*: roughly the width of one italic letter at 10 pt, see
:func:`latex_width`). Out: :class:`Broken` — the lines of the form (the first continues a
``&= `` row, the others become ``&\quad ...`` rows) plus the named entries that replaced
matrices too wide for the page (``\alpha_{11} = ...``, as the source document does).

Widths are estimated from the LaTeX text: commands count as the glyph they draw, a
``pmatrix`` as the sum of its widest cells, a fraction as its wider part, scripts at 70 %.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field
from itertools import product as cartesian

import sympy as sp

from robodyn.solvers.unevaluated import CrossProduct
from robodyn.templates.notation import LatexPrinter, split_matmul
from robodyn.templates.notation_rules import positive_first

__all__ = ["TEXT_WIDTH", "latex_width", "Broken", "EntryNamer", "break_form", "named_entries"]

# The text width of the LaTeX document (A4, 2.5 cm margins, 10 pt: 455 pt) in units.
TEXT_WIDTH = 64.0
_INDENT = 2.0      # \quad on continuation lines
_COMMAND_WIDTH = {
    "quad": 2.0, "qquad": 4.0, ",": 0.3, ";": 0.5, ":": 0.4, " ": 0.5, "!": -0.3,
    "times": 2.0, "cdot": 1.2, "left": 0.0, "right": 0.0, "cos": 3.0, "sin": 3.0,
    "int": 1.5, "limits": 0.0, "partial": 1.0, "ldots": 2.0, "dots": 2.0,
}
_WRAPPERS = {"dot", "ddot", "mathbf", "mathrm", "boldsymbol", "hat", "vec", "bar",
             "operatorname", "text", "mathit", "tilde"}
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|[{}^_&]|\s+|.", re.S)


def _group(tokens: list[str], start: int) -> tuple[list[str], int]:
    """The tokens of the group at ``start`` (braced or a single token) and the next index."""
    if start >= len(tokens):
        return [], start
    if tokens[start] != "{":
        return [tokens[start]], start + 1
    depth, index = 0, start
    while index < len(tokens):
        if tokens[index] == "{":
            depth += 1
        elif tokens[index] == "}":
            depth -= 1
            if depth == 0:
                return tokens[start + 1:index], index + 1
        index += 1
    return tokens[start + 1:], len(tokens)


def _split_top(tokens: list[str], separator: str) -> list[list[str]]:
    """Split tokens at ``separator`` outside braces and nested environments."""
    parts, current, depth = [], [], 0
    for token in tokens:
        if token in ("{", r"\begin"):
            depth += 1
        elif token in ("}", r"\end"):
            depth -= 1
        if token == separator and depth == 0:
            parts.append(current)
            current = []
        else:
            current.append(token)
    parts.append(current)
    return parts


def _matrix_width(body: list[str]) -> float:
    rows = [_split_top(row, "&") for row in _split_top(body, r"\\")]
    columns = max(len(row) for row in rows)
    widest = [0.0] * columns
    for row in rows:
        for index, cell in enumerate(row):
            widest[index] = max(widest[index], _width(cell))
    return sum(widest) + 2.0 * (columns - 1) + 2.0


def _width(tokens: list[str]) -> float:
    total, index = 0.0, 0
    while index < len(tokens):
        token = tokens[index]
        index += 1
        if token.isspace() or token in "{}&":
            if token == "{":
                group, index = _group(tokens, index - 1)
                total += _width(group)
            continue
        if token in ("^", "_"):
            group, index = _group(tokens, index)
            total += 0.7 * _width(group)
        elif token == r"\begin":
            _, index = _group(tokens, index)
            body, depth = [], 1
            while index < len(tokens) and depth:
                if tokens[index] == r"\begin":
                    depth += 1
                elif tokens[index] == r"\end":
                    depth -= 1
                if depth:
                    body.append(tokens[index])
                index += 1
            _, index = _group(tokens, index)
            total += _matrix_width(body)
        elif token == r"\frac":
            top, index = _group(tokens, index)
            bottom, index = _group(tokens, index)
            total += max(_width(top), _width(bottom)) + 0.4
        elif token[0] == "\\" and token[1:] in _WRAPPERS:
            group, index = _group(tokens, index)
            total += _width(group)
        elif token[0] == "\\":
            total += _COMMAND_WIDTH.get(token[1:], 1.0)
        elif token in "+-=<>":
            total += 2.0
        elif token in "()[]|,.":
            total += 0.6
        else:
            total += 1.0
    return total


@functools.lru_cache(maxsize=8192)
def latex_width(tex: str) -> float:
    r"""Estimated width of a LaTeX math string, in units (``latex_width("a + b") == 4``).
    Kept per string: the line breaker measures a form, then its pieces, then the lines
    they join into, and the same pieces come again in the next form of a chain."""
    return _width(_TOKEN.findall(tex))


@dataclass
class EntryNamer:
    r"""Hands out names for matrix entries (``alpha``, ``beta``...), skipping used names."""

    taken: set[str] = field(default_factory=set)
    letters: tuple[str, ...] = ("alpha", "beta", "gamma", "delta", "eta", "kappa", "lambda",
                                "mu", "nu", "xi", "sigma", "chi", "psi", "zeta")
    _next: int = 0

    def next(self) -> str:
        for _ in range(len(self.letters)):
            letter = self.letters[self._next % len(self.letters)]
            self._next += 1
            if letter not in self.taken:
                return letter
        letter = self.letters[self._next % len(self.letters)]
        self._next += 1
        return letter


@dataclass
class Broken:
    """The lines of one form and the entries named to make it fit."""

    lines: list[str]
    definitions: list[tuple[str, list[str]]] = field(default_factory=list)


class _Breaker:
    def __init__(self, printer: LatexPrinter, namer: EntryNamer, entry_name: str | None = None):
        self.printer = printer
        self.namer = namer
        self.entry_name = entry_name
        self.definitions: list[tuple[str, list[str]]] = []

    def tex(self, node) -> str:
        return self.printer.doprint(node)

    def lines(self, node, width: float) -> list[str]:
        tex = self.tex(node)
        if latex_width(tex) <= width:
            return [tex]
        if isinstance(node, sp.MatrixBase):
            return [self.tex(self.named(node))]
        if isinstance(node, (sp.MatAdd, sp.Add)):
            return self.sum_lines(node, width)
        if isinstance(node, sp.MatMul):
            return self.joined(self.matmul_parts(node), " ", width)
        if isinstance(node, CrossProduct):
            return self.joined([self.operand(node.left), r"\times", self.operand(node.right)],
                               " ", width)
        if isinstance(node, sp.Transpose) and isinstance(node.arg, sp.MatrixBase):
            return [self.tex(sp.Transpose(self.named(node.arg)))]
        if isinstance(node, sp.Mul) and any(f.is_Add for f in node.args):
            return self.mul_lines(node, width)
        return [tex]

    # pieces are (tex, node-or-None, parenthesised); a piece too wide on its own is broken
    def operand(self, node):
        return (node, isinstance(node, (sp.MatAdd, CrossProduct, sp.Add)))

    def matmul_parts(self, node):
        negative, scalar, matrices = split_matmul(node)
        parts = ["-"] if negative else []
        if scalar != 1:
            parts.append((scalar, scalar.is_Add))
        return parts + [(m, isinstance(m, (sp.MatAdd, CrossProduct))) for m in matrices]

    def piece_lines(self, piece, width: float) -> list[str]:
        if isinstance(piece, str):
            return [piece]
        node, parens = piece
        if not parens:
            return self.lines(node, width)
        inner = self.lines(node, width - 2)
        if len(inner) == 1:
            return [r"\left(%s\right)" % inner[0]]
        return ([r"\left(%s \right." % inner[0]] + inner[1:-1]
                + [r"\left. %s\right)" % inner[-1]])

    def joined(self, pieces, glue: str, width: float) -> list[str]:
        lines: list[str] = []
        for piece in pieces:
            room = width if not lines else width - _INDENT
            for part in self.piece_lines(piece, room):
                if lines and latex_width(lines[-1] + glue + part) <= (
                        width if len(lines) == 1 else width - _INDENT):
                    lines[-1] += glue + part
                else:
                    lines.append(part)
        return lines

    def sum_lines(self, node, width: float) -> list[str]:
        if isinstance(node, sp.MatAdd):  # a display sum: keep the order it was written in
            terms = list(node.args)
        else:   # the printer's order: positive terms first, as a teacher writes them
            terms = positive_first(self.printer, node) or self.printer._as_ordered_terms(node)
        pieces: list[str] = []
        for index, term in enumerate(terms):
            sign = ""
            if isinstance(term, sp.Expr) and not isinstance(term, sp.MatrixExpr) \
                    and term.could_extract_minus_sign():
                term, sign = -term, "- "
            elif isinstance(term, sp.MatMul) and split_matmul(term)[0]:
                _, scalar, matrices = split_matmul(term)
                term, sign = sp.MatMul(*([scalar] if scalar != 1 else []), *matrices,
                                       evaluate=False), "- "
            elif index:
                sign = "+ "
            parens = isinstance(term, sp.Add) or (
                isinstance(term, sp.Expr) and term.is_Add)
            parts = self.piece_lines((term, parens), width - _INDENT - 2)
            pieces.append(sign + parts[0])
            pieces.extend(parts[1:])
        lines: list[str] = []
        for piece in pieces:
            limit = width if len(lines) <= 1 else width - _INDENT
            if lines and latex_width(lines[-1] + " " + piece) <= limit:
                lines[-1] += " " + piece
            else:
                lines.append(piece)
        return lines

    def mul_lines(self, node, width: float) -> list[str]:
        sums = [f for f in node.args if f.is_Add]
        longest = max(sums, key=lambda f: latex_width(self.tex(f)))
        rest = sp.Mul(*[f for f in node.args if f is not longest])
        prefix = self.tex(rest) + " " if rest != 1 else ""
        inner = self.sum_lines(longest, width - latex_width(prefix) - 2)
        if len(inner) == 1:
            return [prefix + r"\left(%s\right)" % inner[0]]
        return ([prefix + r"\left(%s \right." % inner[0]] + inner[1:-1]
                + [r"\left. %s\right)" % inner[-1]])

    def named(self, matrix: sp.MatrixBase) -> sp.ImmutableMatrix:
        shown, named = named_entries(matrix, self.entry_name or self.namer.next())
        self.definitions += [(self.tex(name), self.lines(value, TEXT_WIDTH - 8)) for name, value in named]
        return shown


def named_entries(matrix: sp.MatrixBase, letter: str) -> tuple[sp.ImmutableMatrix, list[tuple]]:
    """A matrix too wide to show, with each non-zero entry named (``β₁``... for a vector,
    ``β₁₂``... for a matrix): the matrix of names and the (name, value) definitions."""
    rows, cols = matrix.shape
    vector = cols == 1 or rows == 1
    entries, named = [], []
    for i, j in cartesian(range(rows), range(cols)):
        value = matrix[i, j]
        if value == 0:
            entries.append(sp.Integer(0))
            continue
        name = sp.Symbol(f"{letter}{max(i, j) + 1 if vector else f'{i + 1}{j + 1}'}")
        entries.append(name)
        named.append((name, value))
    return sp.ImmutableMatrix(rows, cols, entries), named


def break_form(form, printer: LatexPrinter, namer: EntryNamer, width: float,
               entry_name: str | None = None) -> Broken:
    r"""Break ``form`` into lines no wider than ``width`` units (first line) and
    ``width - 2`` (the ``\quad`` continuation lines). ``entry_name`` (``"G"``): the name of
    a too-wide result's entries (G_1, G_2...) instead of the namer's next letter."""
    breaker = _Breaker(printer, namer, entry_name)
    lines = breaker.lines(form, width)
    return Broken(lines=lines, definitions=breaker.definitions)
