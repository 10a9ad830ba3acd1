"""Matrix literals (a mixin of the grammar's parser).

``[a, b, c]`` is a 3x1 column, ``[[a, b], [c, d]]`` a matrix by rows, and in LaTeX
``\\begin{pmatrix} a & b \\\\ c & d \\end{pmatrix}``. A matrix is only ever a whole
answer (possibly wrapped in parentheses, possibly followed by ``^T``): before any
recursion, :meth:`MatrixRules.match_brackets` pairs every bracket and
:meth:`MatrixRules.matrix_span` decides whether the whole text is one literal.
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.expressions.tokens import (
    AMP, BEGIN, CLOSERS, COMMA, END, LBRACE, LBRACK, NAME, OP, OPENERS, RBRACE, RBRACK, ROWSEP,
    SHOWN,
)

__all__ = ["MatrixRules"]


class MatrixRules:
    """Bracket pairing and matrix literals for :class:`~.grammar.Parser`."""

    def match_brackets(self) -> dict[int, tuple[int, bool]]:
        """Pair every opener with its closer, iteratively, before any recursion.

        Returns ``{opener index: (closer index, holds a top-level comma)}``. Raises for
        an unmatched or mismatched bracket and for nesting deeper than ``max_depth``.
        """
        stack: list[list] = []
        pairs: dict[int, tuple[int, bool]] = {}
        for index, token in enumerate(self.tokens):
            if token.kind in OPENERS:
                stack.append([index, False])
                if len(stack) > self.limits.max_depth:
                    raise self.error(f"the expression is nested too deeply (more than "
                                     f"{self.limits.max_depth} levels)", token.pos)
            elif token.kind in CLOSERS:
                if not stack:
                    raise self.error(f"unmatched {SHOWN.get(token.kind, 'end')}", token.pos)
                opener, comma = stack.pop()
                opening = self.tokens[opener]
                if OPENERS[opening.kind] != token.kind:
                    raise self.error(f"{SHOWN[token.kind]} does not match "
                                     f"{SHOWN[opening.kind]} at position {opening.pos + 1}",
                                     token.pos)
                pairs[opener] = (index, comma)
            elif token.kind == COMMA and stack:
                stack[-1][1] = True
        if stack:
            opening = self.tokens[stack[-1][0]]
            raise self.error(f"{SHOWN[opening.kind]} is never closed", opening.pos)
        return pairs

    def matrix_span(self, pairs: dict[int, tuple[int, bool]]) -> tuple[int, int] | None:
        """If the whole text is one matrix literal, return (wrapping groups, transpose tokens)."""
        tokens = self.tokens
        last = len(tokens) - 2
        transpose = 0
        if last >= 2 and tokens[last - 1].kind == OP and tokens[last - 1].value == "^":
            if tokens[last].kind == NAME and tokens[last].value.full == "T":
                transpose = 2
        if (not transpose and last >= 4 and tokens[last].kind == RBRACE
                and tokens[last - 1].kind == NAME and tokens[last - 1].value.full == "T"
                and tokens[last - 2].kind == LBRACE and tokens[last - 3].kind == OP
                and tokens[last - 3].value == "^"):
            transpose = 4
        for strip in ((transpose, 0) if transpose else (0,)):
            first, end = 0, last - strip
            while first < end and pairs.get(first, (None,))[0] == end:
                kind = tokens[first].kind
                if kind == BEGIN or (kind == LBRACK and (not self.latex or pairs[first][1]
                                                        or tokens[first + 1].kind == LBRACK)):
                    return first, strip
                first, end = first + 1, end - 1
        return None

    def matrix(self) -> sp.ImmutableMatrix:
        start = self.peek()
        rows = self.environment() if start.kind == BEGIN else self.bracket_matrix()
        width = len(rows[0][0])
        for row, position in rows[1:]:
            if len(row) != width:
                raise self.error(f"every row of a matrix needs {width} entries, this one has "
                                 f"{len(row)}", position)
        self.count(start.pos)
        return sp.ImmutableMatrix([row for row, _ in rows])

    def bracket_matrix(self) -> list[tuple[list, int]]:
        """``[a, b, c]`` -> one column; ``[[a, b], [c, d]]`` -> rows."""
        opening = self.advance()
        self.enter(opening.pos)
        if self.at(RBRACK):
            raise self.error("empty vector", opening.pos)
        if not self.at(LBRACK):
            column = [([entry], position) for entry, position in self.entries(RBRACK)]
            self.leave()
            return column
        rows = []
        while True:
            if not self.at(LBRACK):
                raise self.error("a matrix is written [[a, b], [c, d]]: expected '['",
                                 self.peek().pos)
            row_start = self.advance()
            self.enter(row_start.pos)
            if self.at(RBRACK):
                raise self.error("empty matrix row", row_start.pos)
            rows.append(([entry for entry, _ in self.entries(RBRACK)], row_start.pos))
            self.leave()
            if self.at(COMMA):
                self.advance()
                continue
            if not self.at(RBRACK):
                raise self.unexpected(self.peek())
            self.advance()
            self.leave()
            return rows

    def entries(self, closer: str) -> list[tuple[sp.Basic, int]]:
        """Comma-separated entries up to and including ``closer``."""
        found = []
        while True:
            token = self.peek()
            if token.kind == LBRACK:
                raise self.error("a matrix has at most two levels of brackets", token.pos)
            found.append((self.expression(), token.pos))
            if self.at(COMMA):
                self.advance()
                continue
            if not self.at(closer):
                raise self.unexpected(self.peek())
            self.advance()
            return found

    def environment(self) -> list[tuple[list, int]]:
        r"""``\begin{pmatrix} a & b \\ c & d \end{pmatrix}`` -> rows."""
        begin = self.advance()
        self.enter(begin.pos)
        rows: list[tuple[list, int]] = [([], begin.pos)]
        while not self.at(END):
            token = self.peek()
            if token.kind in (AMP, ROWSEP, END):
                raise self.error("empty matrix entry", token.pos)
            rows[-1][0].append(self.expression())
            if self.at(AMP):
                self.advance()
                if self.at(ROWSEP) or self.at(END):
                    raise self.error("empty matrix entry", self.peek().pos)
            elif self.at(ROWSEP):
                self.advance()
                if not self.at(END):
                    rows.append(([], self.peek().pos))
            elif not self.at(END):
                raise self.unexpected(self.peek())
        end = self.advance()
        if end.value != begin.value:
            raise self.error(f"\\end{{{end.value}}} does not match \\begin{{{begin.value}}}",
                             end.pos)
        if not rows[0][0]:
            raise self.error("empty matrix", begin.pos)
        self.leave()
        return rows
