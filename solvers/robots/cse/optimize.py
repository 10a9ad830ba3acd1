"""A post-pass on a straight-line program: the same outputs in fewer operations.

In: a :class:`~robodyn.solvers.robots.cse.program.CSEBlock` (assignments in order, outputs).
Out: an equivalent CSEBlock -- same outputs as functions of the same inputs -- whose
operation count (:func:`~robodyn.solvers.robots.cse.program.count_operations`, numbers
counted as the floats they print as) is never larger.

The recursion names every component as it is made, so each assignment is small but the
program is not globally tight. Three rewrites, each kept only where it lowers the count
(the count of the expressions it touches is measured before and after, so a rewrite can
never make the program worse), repeated until none applies:

- **inlining** a temporary into the assignments that read it, when the readers absorb it
  for less than it costs: ``t = 0.5 x`` read as ``3 t`` becomes ``1.5 x``; a sum read once
  under a number folds the number into its terms; first of all, a temporary read once goes
  into its reader whenever that costs nothing, so that the sums it joins can be factored;
- **factoring** a common factor out of terms of one sum: ``a x + a y`` -> ``a (x + y)``
  (a symbol stays in the expression; a number needs its own temporary ``x + y``, since
  sympy distributes numbers over sums);
- **sharing** a product of two symbols that several assignments compute (``a b`` in
  ``a b + c`` and ``2 a b - d``): one new temporary for it.

Every rewrite is an identity of real arithmetic (no division, no cancellation), so the
block computes the same values; the outputs keep their temporaries.
"""

from __future__ import annotations

from collections import defaultdict
from itertools import combinations

import sympy as sp
from sympy.core.basic import _args_sortkey

from robodyn.solvers.robots.cse.program import CSEBlock, floated

__all__ = ["optimized"]


def _below_zero(number: sp.Expr) -> bool:
    """number < 0 without sympy's assumption system (slow) for the usual Rationals."""
    if number.is_Rational:
        return number.p < 0
    return bool(number.is_negative)


def _negative(term: sp.Expr) -> bool:
    if term.is_Number:
        return _below_zero(term)
    return term.is_Mul and term.args[0].is_Number and _below_zero(term.args[0])


def _cost(expr: sp.Expr, alone: bool = True) -> int:
    """``count_operations([expr])`` without building the floated copy (the rules of sympy's
    ``count_ops``: a sum of n terms n - 1 ADD/SUB, plus NEG when every term is negative; a
    product of k factors, the numbers together one factor, k - 1 MUL, plus NEG when its
    coefficient is negative and it is not a term of a sum; POW, DIV for x**-1, one per
    function). ``alone``: not a term of a sum."""
    if expr.is_Symbol:
        return 0
    if expr.is_number:
        return 1 if expr.is_Integer and expr.p < 0 and alone else 0
    if expr.is_Add:
        negative = [_negative(t) for t in expr.args]
        return len(expr.args) - 1 + all(negative) + \
            sum(_cost(-t if n else t, False) for t, n in zip(expr.args, negative))
    if expr.is_Mul:
        coefficient, factors = sp.S.One, []
        for factor in expr.args:
            if factor.is_number:
                coefficient *= factor
            else:
                factors.append(factor)
        negation = 0
        if _below_zero(coefficient):
            negation, coefficient = 1, -coefficient
        count = len(factors) + (coefficient != 1)
        return negation + count - 1 + sum(_cost(f) for f in factors)
    if expr.is_Pow:
        return 1 + _cost(expr.base) + _cost(expr.exp)
    if expr.is_Function:
        return 1 + sum(_cost(a) for a in expr.args)
    return sp.count_ops(floated(expr))


class _Straight:
    """A mutable straight-line program: temporaries in order, who reads whom, costs."""

    def __init__(self, block: CSEBlock, prefix: str):
        self.order = [temp for temp, _ in block.assignments]
        self.expr = dict(block.assignments)
        self.cost = {temp: _cost(expr) for temp, expr in block.assignments}
        self.outputs = block.outputs
        self.pinned = {s for s in block.outputs.free_symbols if s in self.expr}
        self.readers: dict[sp.Symbol, set[sp.Symbol]] = defaultdict(set)
        for temp, expr in block.assignments:
            for s in expr.free_symbols:
                if s in self.expr:
                    self.readers[s].add(temp)
        self.prefix, self.fresh = prefix, 0

    def set(self, temp: sp.Symbol, expr: sp.Expr, cost: int | None = None) -> None:
        old = self.expr[temp]
        for s in old.free_symbols - expr.free_symbols:
            if s in self.expr:
                self.readers[s].discard(temp)
        for s in expr.free_symbols:
            if s in self.expr:
                self.readers[s].add(temp)
        self.expr[temp] = expr
        self.cost[temp] = _cost(expr) if cost is None else cost

    def remove(self, temp: sp.Symbol) -> None:
        for s in self.expr[temp].free_symbols:
            if s in self.expr:
                self.readers[s].discard(temp)
        self.order.remove(temp)
        del self.expr[temp], self.cost[temp]
        self.readers.pop(temp, None)

    def insert_before(self, first_reader: sp.Symbol, expr: sp.Expr) -> sp.Symbol:
        temp = sp.Symbol(f"{self.prefix}{self.fresh}", real=True)
        self.fresh += 1
        self.order.insert(self.order.index(first_reader), temp)
        self.expr[temp], self.cost[temp] = expr, _cost(expr)
        for s in expr.free_symbols:
            if s in self.expr:
                self.readers[s].add(temp)
        return temp

    def block(self) -> CSEBlock:
        return CSEBlock(tuple((t, self.expr[t]) for t in self.order), self.outputs)


def _inline_single(program: _Straight) -> None:
    """Every temporary read by one assignment only goes into it when that costs nothing:
    the sums it joins are then open to factoring and sharing (``t = a x + b`` read as
    ``t + a y`` becomes ``a x + a y + b``, then ``a (x + y) + b``)."""
    for temp in list(program.order):
        readers = program.readers[temp]
        if temp in program.pinned or len(readers) != 1:
            continue
        (reader,) = readers
        new = program.expr[reader].xreplace({temp: program.expr[temp]})
        cost = _cost(new)
        if cost <= program.cost[temp] + program.cost[reader]:
            program.set(reader, new, cost)
            program.remove(temp)


def _inline(program: _Straight) -> bool:
    changed = False
    for temp in list(program.order):
        if temp in program.pinned or temp not in program.expr:
            continue
        readers, value = program.readers[temp], program.expr[temp]
        if not readers or not (len(readers) == 1 or _scaled(value)):
            continue   # only a single reader or a scaled symbol can absorb a temporary
        new = {r: program.expr[r].xreplace({temp: value}) for r in readers}
        costs = {r: _cost(e) for r, e in new.items()}
        before = program.cost[temp] + sum(program.cost[r] for r in readers)
        if sum(costs.values()) < before:
            for r, e in new.items():
                program.set(r, e, costs[r])
            program.remove(temp)
            changed = True
    return changed


def _all_negative(expr: sp.Expr) -> bool:
    terms = expr.args if expr.is_Add else (expr,)
    return all(_negative(t) for t in terms)


def _scaled(expr: sp.Expr) -> bool:
    return expr.is_Mul and expr.args[0].is_Number


def _split(term: sp.Expr) -> tuple[sp.Expr, tuple[sp.Expr, ...]]:
    """(numeric coefficient, other factors) of one term of a sum."""
    coefficient, rest = term.as_coeff_mul()
    return coefficient, rest


def _factor(program: _Straight) -> bool:
    changed = False
    for temp in list(program.order):
        expr = program.expr.get(temp)
        if expr is None or not expr.is_Add:
            continue
        best = _best_factoring(program, temp, expr)
        if best is not None:
            new_expr, helper = best
            if helper is not None:
                name = program.insert_before(temp, helper)
                new_expr = new_expr.xreplace({_HOLE: name})
            program.set(temp, new_expr)
            changed = True
    return changed


_HOLE = sp.Symbol("_hole_")


def _best_factoring(program: _Straight, temp: sp.Symbol, expr: sp.Add):
    """(new expression, helper sum or None) that lowers the cost the most, or None."""
    terms = expr.args
    split = [_split(t) for t in terms]
    by_symbol: dict[sp.Expr, list[int]] = defaultdict(list)
    by_number: dict[sp.Expr, list[int]] = defaultdict(list)
    for i, (coefficient, rest) in enumerate(split):
        for factor in set(rest):
            base = factor.base if factor.is_Pow and factor.exp.is_Integer and factor.exp > 0 \
                else factor
            by_symbol[base].append(i)
        if abs(coefficient) != 1:
            by_number[abs(coefficient)].append(i)
    old = program.cost[temp]
    best, best_gain = None, 0
    for factor, members in by_symbol.items():
        if len(members) < 2:
            continue
        inner = sp.Add(*(terms[i] / factor for i in members))
        rest = [terms[i] for i in range(len(terms)) if i not in members]
        # -a x - a y -> -(a (x + y)): a subtraction, not a negated sum.
        product = -sp.Mul(factor, -inner) if _all_negative(inner) else sp.Mul(factor, inner)
        new = sp.Add(product, *rest)
        gain = old - _cost(new)
        if gain > best_gain:
            best, best_gain = (new, None), gain
    for number, members in by_number.items():
        if len(members) < 2:
            continue
        inner = sp.Add(*(terms[i] / number for i in members))
        rest = [terms[i] for i in range(len(terms)) if i not in members]
        new = sp.Add(number * _HOLE, *rest)
        gain = old - _cost(new) - _cost(inner)
        if gain > best_gain:
            best, best_gain = (new, inner), gain
    return best


def _products(expr: sp.Expr):
    """The Mul terms of ``expr`` (itself when a product, its terms when a sum)."""
    terms = expr.args if expr.is_Add else (expr,)
    return [t for t in terms if t.is_Mul]


def _share(program: _Straight) -> bool:
    """Name every product of two factors that at least two assignments compute (most
    readers first), where it lowers the count."""
    where: dict[tuple, set[sp.Symbol]] = defaultdict(set)
    for temp in program.order:
        for product in _products(program.expr[temp]):
            factors = {f for f in product.args if not f.is_Number}
            for pair in combinations(sorted(factors, key=_order_key), 2):
                where[pair].add(temp)
    changed = False
    # Most readers first; ties in the order the program meets them (a stable sort).
    for pair, temps in sorted(where.items(), key=lambda kv: -len(kv[1])):
        if len(temps) < 2:
            break
        temps = {t for t in temps if t in program.expr}
        product = sp.Mul(*pair)
        hole = {t: program.expr[t].subs(product, _HOLE) for t in temps}
        reading = {t: e for t, e in hole.items() if e.has(_HOLE)}
        if len(reading) < 2:
            continue
        gain = sum(program.cost[t] - _cost(e) for t, e in reading.items()) - _cost(product)
        if gain > 0:
            name = program.insert_before(min(reading, key=program.order.index), product)
            for t, e in reading.items():
                program.set(t, e.xreplace({_HOLE: name}))
            changed = True
    return changed


def _order_key(factor: sp.Expr) -> tuple:
    """A sort key that is the same in every run: symbols by name, then anything else (a
    power, a cosine, a sum) in sympy's structural order, without printing it."""
    return (0, factor.name, 0) if factor.is_Symbol else (1, "", _args_sortkey(factor))


def _drop_aliases(program: _Straight) -> None:
    """A temporary that is just another symbol is replaced by that symbol where read."""
    for temp in list(program.order):
        value = program.expr[temp]
        if value.is_Symbol and temp not in program.pinned:
            for reader in list(program.readers[temp]):
                program.set(reader, program.expr[reader].xreplace({temp: value}))
            program.remove(temp)


def _free_prefix(block: CSEBlock, prefix: str) -> str:
    names = {s.name for s in block.symbols_read()} | {t.name for t, _ in block.assignments}
    while any(n.startswith(prefix) and n[len(prefix):].isdigit() for n in names):
        prefix += "o"
    return prefix


def optimized(block: CSEBlock, prefix: str = "xo") -> CSEBlock:
    """``block`` rewritten by inlining, factoring and sharing while each lowers the count;
    new temporaries are ``prefix`` + a number (a prefix no symbol of ``block`` uses)."""
    program = _Straight(block, _free_prefix(block, prefix))
    _inline_single(program)
    while _inline(program) | _factor(program) | _share(program):
        _drop_aliases(program)
    return program.block()
