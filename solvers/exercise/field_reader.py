"""Typed, located reading of plain YAML data: the validation layer of the loaders.

A :class:`FieldReader` wraps the data and line table of one file and reads fields by key
path, raising :class:`ExerciseError` with the file, line and dotted key of the offending
field. Expressions are read with robodyn's own parser (never ``sympify``); every number in
them is finite and at most 1e40 in magnitude (:data:`~robodyn.solvers.expressions.numbers.MAX_MAGNITUDE`).
"""

from __future__ import annotations

from typing import Any, Callable, Iterable

import sympy as sp

from robodyn.solvers.errors import ExerciseError, ExpressionError
from robodyn.solvers.expressions.numbers import out_of_range
from robodyn.solvers.expressions.parser import parse_expression
from robodyn.solvers.expressions.units import split_angle
from robodyn.solvers.exercise.yaml_source import Lines, _dotted

__all__ = ["FieldReader", "dotted"]

dotted = _dotted


class FieldReader:
    """Read fields of one YAML document; ``symbol(name)`` makes the symbols of its formulas."""

    def __init__(self, data: Any, lines: Lines, file: str, symbol: Callable[[str], sp.Symbol]):
        self.data = data
        self.lines = lines
        self.file = file
        self.symbol = symbol

    # -- locating -----------------------------------------------------------------
    def line(self, path: tuple) -> int | None:
        while path and path not in self.lines:
            path = path[:-1]
        return self.lines.get(path)

    def error(self, path: tuple, message: str, hint: str | None = None) -> ExerciseError:
        return ExerciseError(dotted(path) or None, message, file=self.file,
                             line=self.line(path), hint=hint)

    def get(self, path: tuple) -> Any:
        value = self.data
        for part in path:
            value = value[part]
        return value

    def has(self, path: tuple) -> bool:
        try:
            self.get(path)
        except (KeyError, IndexError, TypeError):
            return False
        return True

    # -- structure ----------------------------------------------------------------
    def mapping(self, path: tuple, allowed: Iterable[str], required: Iterable[str] = ()) -> dict:
        value = self.get(path)
        what = dotted(path) or "the file"
        if not isinstance(value, dict):
            raise self.error(path, f"expected a mapping (key: value lines), got {_kind(value)}",
                             hint=f"{what} must be a YAML mapping")
        allowed = tuple(allowed)
        for key in value:
            if key not in allowed:
                raise self.error(path + (key,), "unknown key",
                                 hint=f"allowed here: {', '.join(allowed)}")
        for key in required:
            if key not in value:
                raise self.error(path, f"missing key '{key}'", hint=f"add '{key}: ...'")
        return value

    def sequence(self, path: tuple, length: int | None = None) -> list:
        value = self.get(path)
        if not isinstance(value, list):
            raise self.error(path, f"expected a list, got {_kind(value)}",
                             hint="write [a, b, c] or one '- item' per line")
        if length is not None and len(value) != length:
            raise self.error(path, f"expected {length} entries, got {len(value)}")
        return value

    def string(self, path: tuple, choices: Iterable[str] | None = None) -> str:
        value = self.get(path)
        if isinstance(value, bool) or not isinstance(value, (str, int, float)):
            raise self.error(path, f"expected a text, got {_kind(value)}")
        value = str(value)
        if choices is not None:
            choices = tuple(choices)
            if value not in choices:
                raise self.error(path, f"'{value}' is not one of: {', '.join(choices)}")
        return value

    def integer(self, path: tuple) -> int:
        value = self.get(path)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(path, f"expected a whole number, got {_kind(value)}")
        return value

    def number(self, path: tuple) -> float:
        value = self.get(path)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(path, f"expected a number, got {_kind(value)}")
        return value

    # -- formulas -----------------------------------------------------------------
    def expression(self, path: tuple) -> sp.Expr:
        """A scalar formula: a YAML number or a text such as ``m*R**2/2``."""
        value = self.get(path)
        expr = self._parse(path, value)
        if isinstance(expr, sp.MatrixBase):
            raise self.error(path, "expected a single value, got a vector or matrix")
        return expr

    def vector(self, path: tuple, length: int = 3) -> sp.ImmutableMatrix:
        """A column vector: a YAML list of formulas, or a text ``[a, b, c]``."""
        value = self.get(path)
        if isinstance(value, list):
            self.sequence(path, length)
            return sp.ImmutableMatrix([self.expression(path + (i,)) for i in range(length)])
        expr = self._parse(path, value)
        if not isinstance(expr, sp.MatrixBase) or expr.shape != (length, 1):
            raise self.error(path, f"expected a list of {length} values",
                             hint="write e.g. [0, 0, -l1]")
        return sp.ImmutableMatrix(expr)

    def matrix(self, path: tuple, rows: int = 3, cols: int = 3) -> sp.ImmutableMatrix:
        """A matrix: a YAML list of rows, each a list of formulas."""
        value = self.get(path)
        hint = "write one row per entry, e.g. [[1, 0, 0], [0, -1, 0], [0, 0, -1]]"
        if isinstance(value, list):
            self.sequence(path, rows)
            entries = []
            for i in range(rows):
                if not isinstance(value[i], list):
                    raise self.error(path + (i,), f"expected a row of {cols} values", hint=hint)
                self.sequence(path + (i,), cols)
                entries.append([self.expression(path + (i, j)) for j in range(cols)])
            return sp.ImmutableMatrix(entries)
        expr = self._parse(path, value)
        if not isinstance(expr, sp.MatrixBase) or expr.shape != (rows, cols):
            raise self.error(path, f"expected a {rows}x{cols} matrix", hint=hint)
        return sp.ImmutableMatrix(expr)

    def angle(self, path: tuple) -> sp.Expr:
        """An angle in radians: a formula (``pi/6``, ``beta``), or one followed by ``deg``
        (``30 deg``, ``30deg``: exactly pi/6) or ``rad``."""
        value = self.get(path)
        if isinstance(value, str):
            text, factor = split_angle(value)
            expr = self._parse(path, text)
            if isinstance(expr, sp.MatrixBase):
                raise self.error(path, "expected a single angle, got a vector or matrix")
            return expr * factor
        return self.expression(path)

    def _parse(self, path: tuple, value: Any) -> sp.Basic:
        if isinstance(value, bool) or value is None or isinstance(value, (dict, list)):
            raise self.error(path, f"expected a formula or a number, got {_kind(value)}")
        text = repr(value) if isinstance(value, float) else str(value)
        try:
            expr = parse_expression(text, new_symbol=self.symbol)
        except ExpressionError as error:
            raise self.error(path, f"cannot read {text!r}: {error}",
                             hint="formulas use + - * / ** ( ), names like m1, and sin cos tan sqrt exp pi") from None
        number = out_of_range(expr)
        if number is not None:
            shown = sp.sstr(number) if len(sp.sstr(number)) < 20 else f"{sp.Float(number, 3)}"
            raise self.error(path, f"the number {shown} in {text[:40]!r} is out of range",
                             hint="numbers are finite and at most 1e40 in magnitude; write it in SI units")
        return expr


def _kind(value: Any) -> str:
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return "true/false"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, (int, float)):
        return f"the number {value}"
    return f"the text {str(value)!r}"


