"""Evaluating expressions at random points of an exercise's domain, without compiling them.

Positive symbols are drawn in [0.5, 2.5], revolute joint angles over a full turn, other
reals in [-2, 2] (seeded by the exercise id, so a run is reproducible); an answer and its
key agree when they agree at every point where the key is finite, to a tolerance relative
to the size of their terms. An answer whose values or term sizes overflow (not finite)
never agrees.
"""

from __future__ import annotations

import zlib
from typing import Any, Mapping

import numpy as np
import sympy as sp

from robodyn.solvers.checking.keys import AnswerKey
from robodyn.solvers.expressions.numbers import as_sympy

__all__ = ["Sampler"]


class Sampler:
    """Evaluates expressions at a fixed set of random points of an exercise's domain.

    Values are numpy complex arrays (one entry per point), computed by walking the sympy
    tree, so nothing is compiled or executed; key values are cached.
    """

    def __init__(self, key: AnswerKey, count: int = 6, tolerance: float = 1e-8):
        rng = np.random.default_rng(zlib.crc32(key.id.encode()))
        names = set(key.symbols.values())
        for value in key.results.values():
            names |= _free_symbols(value)
        self.points: dict[sp.Symbol, np.ndarray] = {}
        for symbol in sorted(names, key=lambda s: s.name):
            if symbol in key.revolute:
                low, high = -np.pi, np.pi
            elif symbol.is_positive:
                low, high = 0.5, 2.5
            else:
                low, high = -2.0, 2.0
            self.points[symbol] = rng.uniform(low, high, count).astype(complex)
        self.count = count
        self.tolerance = tolerance
        self._cache: dict[sp.Basic, tuple[np.ndarray, np.ndarray]] = {}

    def evaluate(self, expr: sp.Basic, override: Mapping[sp.Symbol, np.ndarray] | None = None,
                 cache: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """(values, magnitudes) at the points; magnitude adds the terms' absolute values."""
        if cache and not override:
            found = self._cache.get(expr)
            if found is None:
                found = self._cache[expr] = self._walk(as_sympy(expr), self.points)
            return found
        points = {**self.points, **override} if override else self.points
        return self._walk(as_sympy(expr), points)

    def same(self, answer: sp.Basic, expected: sp.Basic,
             override: Mapping[sp.Symbol, np.ndarray] | None = None) -> bool:
        """True when ``answer`` equals ``expected`` at every point where the key is finite."""
        a, a_mag = self.evaluate(answer)
        k, k_mag = self.evaluate(expected, override, cache=override is None)
        return self.close(a, a_mag, k, k_mag)

    def close(self, a, a_mag, k, k_mag) -> bool:
        with np.errstate(all="ignore"):
            usable = np.isfinite(k) & np.isfinite(k_mag)
            if usable.sum() < max(2, self.count // 2):
                return bool(np.all(np.isnan(a) == np.isnan(k)))
            scale = np.maximum(np.maximum(np.abs(k_mag), np.abs(a_mag)), 1e-300)
            error = np.abs(a - k)
            # an answer whose numbers overflow (inf terms) would make the tolerance infinite
            good = np.isfinite(a) & np.isfinite(a_mag) & (error <= self.tolerance * scale)
        return bool(np.all(good[usable]))

    def _walk(self, e: sp.Basic, points) -> tuple[np.ndarray, np.ndarray]:
        with np.errstate(all="ignore"):
            return self._node(e, points)

    def _node(self, e: sp.Basic, points) -> tuple[np.ndarray, np.ndarray]:
        n = self.count
        if e.is_Symbol:
            value = points.get(e)
            if value is None:  # a symbol outside the table (only the key can have one)
                value = points.setdefault(e, np.random.default_rng(zlib.crc32(e.name.encode()))
                                          .uniform(-2.0, 2.0, n).astype(complex))
            return value, np.abs(value)
        if e.is_Number or e.is_NumberSymbol:
            try:
                # exact rationals straight from their integers: complex(e) goes through evalf
                number = complex(int(e.p) / int(e.q)) if e.is_Rational else complex(e)
            except (OverflowError, TypeError, ZeroDivisionError):
                number = complex(np.inf)
            value = np.full(n, number)
            return value, np.abs(value)
        if e.is_Add:
            value, mag = np.zeros(n, complex), np.zeros(n)
            for arg in e.args:
                v, m = self._node(arg, points)
                value, mag = value + v, mag + m
            return value, mag
        if e.is_Mul:
            value, mag = np.ones(n, complex), np.ones(n)
            for arg in e.args:
                v, m = self._node(arg, points)
                value, mag = value * v, mag * m
            return value, mag
        if e.is_Pow:
            base, base_mag = self._node(e.base, points)
            exponent, _ = self._node(e.exp, points)
            value = np.power(base, exponent)
            if e.exp.is_number and e.exp.is_real:
                return value, np.power(base_mag, float(e.exp))
            return value, np.abs(value)
        function = _NUMPY_FUNCTIONS.get(type(e))
        if function is not None:
            argument, _ = self._node(e.args[0], points)
            value = function(argument)
            return value, np.abs(value)
        # Anything else the key may hold (Abs, a Piecewise...): sympy evaluates it point by point.
        values = []
        for index in range(n):
            substitution = {s: sp.Float(points[s][index].real, 17) for s in e.free_symbols if s in points}
            try:
                values.append(complex(e.xreplace(substitution).evalf()))
            except (TypeError, ValueError):
                values.append(complex(np.nan))
        value = np.array(values, complex)
        return value, np.abs(value)


_NUMPY_FUNCTIONS = {sp.sin: np.sin, sp.cos: np.cos, sp.tan: np.tan, sp.exp: np.exp}


def _free_symbols(value: Any) -> set:
    if isinstance(value, dict):
        return set().union(*(_free_symbols(v) for v in value.values())) if value else set()
    return set(value.free_symbols) if isinstance(value, sp.Basic) else set()
