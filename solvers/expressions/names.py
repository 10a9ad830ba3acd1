"""Names in a formula: known symbols, new ones, split LaTeX runs, and suggestions.

``m_2`` is read as ``m2`` when the exercise has that symbol; an unknown name gets a hint
built from the known ones (``m3g`` -> "did you mean 'm3*g'?"). A mixin of the grammar's
parser.
"""

from __future__ import annotations

from typing import Mapping

import sympy as sp

from robodyn.solvers.expressions.tokens import LPAREN, NAME, Name, Token

__all__ = ["NameRules"]

_UNSUPPORTED_FUNCTIONS = frozenset({
    "ln", "log", "asin", "acos", "atan", "arcsin", "arccos", "arctan", "atan2", "sinh",
    "cosh", "tanh", "sec", "csc", "cot", "abs", "min", "max"})


class NameRules:
    """:meth:`name` for :class:`~.grammar.Parser`."""

    def name(self) -> sp.Basic:
        token = self.advance()
        name: Name = token.value
        if not self.latex and self.at(LPAREN) and not self.peek().space:
            raise self.error(f"unknown function '{name.full}'" + (
                f" (write '{name.full}*(...)' to multiply)" if name.full in self.symbols
                else ""), token.pos)
        self.count(token.pos)
        if name.full == "pi":
            return sp.pi
        if name.full in self.symbols:
            return self.symbols[name.full]
        if name.full in self.created:
            return self.created[name.full]
        if name.letters and all(letter in self.symbols for letter in name.letters[:-1]) \
                and (name.letters[-1] + name.tail) in self.symbols:
            # A LaTeX run like ``mgl`` or ``gc_2``: read the letters one by one, so that a
            # power or subscript binds to the last letter only (``mR^2`` is m*R**2).
            letters = name.letters
            for offset in range(len(letters) - 1, 0, -1):
                piece = letters[offset] + (name.tail if offset == len(letters) - 1 else "")
                self.pending.append(Token(NAME, Name(piece), token.pos + offset, False))
            return self.symbols[letters[0]]
        if name.full in _UNSUPPORTED_FUNCTIONS:
            raise self.error(f"unknown function '{name.full}'", token.pos)
        squeezed = _squeezed(name.full)
        if squeezed != name.full and squeezed in self.symbols:
            return self.symbols[squeezed]  # a textbook subscript written plainly: m_2 is m2
        if self.new_symbol is not None:
            symbol = self.created[name.full] = self.new_symbol(name.full)
            return symbol
        raise self.error(f"unknown symbol '{name.full}'" + _suggestion(name.full, self.symbols),
                         token.pos)



def _squeezed(name: str) -> str:
    """``m_1`` -> ``m1``, ``theta_2_dot`` -> ``theta2_dot``: underscores dropped, the
    derivative suffix kept."""
    stem, dot, suffix = name.rpartition("_d")
    core, ending = (stem, dot + suffix) if dot and suffix in ("ot", "dot") else (name, "")
    return core.replace("_", "") + ending


def _suggestion(name: str, symbols: Mapping[str, sp.Basic]) -> str:
    """A hint for an unknown name: ``m_1`` -> m1, ``m3g`` -> m3*g (when those are known)."""
    if not symbols:
        return ""
    squeezed = _squeezed(name)
    if squeezed != name and squeezed in symbols:
        return f" (did you mean '{squeezed}'?)"
    if len(name) <= 40:
        # split[i]: a way to write name[:i] as known names, found left to right
        split: list[list[str] | None] = [[]] + [None] * len(name)
        for end in range(1, len(name) + 1):
            for begin in range(end):
                if split[begin] is not None and name[begin:end] in symbols:
                    split[end] = split[begin] + [name[begin:end]]
                    break
        if split[-1] is not None and len(split[-1]) > 1:
            return f" (did you mean '{'*'.join(split[-1])}'?)"
    return ""
