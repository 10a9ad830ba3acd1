"""Straight-line programs: names reused, outputs equal to the expressions they stand for."""

import sympy as sp

from robodyn.solvers.robots.cse.program import (ZERO3, CSEBlock, Program, add, count_operations,
                                                cross, cross_z, floated, matTvec, matvec, scale,
                                                sub, symbols_read)

a, b, c, x, y = sp.symbols("a b c x y", real=True)


def test_a_program_names_each_new_expression_once_and_reuses_it():
    program = Program("t")
    s = program.name(a * b + c)
    assert s == sp.Symbol("t0", real=True)
    assert program.name(a * b + c) is s          # met again: the old name
    assert program.name(a) == a                  # a symbol is written inline
    assert program.name(-x) == -x                # so is -symbol
    assert program.name(sp.sqrt(2)) == sp.sqrt(2)   # exact constants stay inline
    # A negative form is named by its positive one: -t, not a new temporary.
    assert program.name(-a * b - c) == -s
    assert program.assignments == [(s, a * b + c)]
    assert program.is_temp(s) and not program.is_temp(a)


def test_block_keeps_only_what_its_outputs_read_and_expands_to_the_expressions():
    program = Program("t")
    u = program.name(sp.sin(x) * a + b)
    v = program.name(u * u + c)
    w = program.name(sp.cos(y) * b + 1)          # not read by the block below
    block = program.block(sp.Matrix([v - u, 2 * v]))
    assert [temp for temp, _ in block.assignments] == [u, v]
    expected = sp.Matrix([(sp.sin(x) * a + b) ** 2 + c - (sp.sin(x) * a + b),
                          2 * ((sp.sin(x) * a + b) ** 2 + c)])
    assert sp.expand(block.expanded() - expected) == sp.zeros(2, 1)
    assert block.symbols_read() == {u, v, a, b, c, x}
    assert w not in block.symbols_read()
    # Numbers in, same numbers out: the program evaluates as the expression does.
    point = {x: sp.Rational(1, 3), a: 2, b: -1, c: 5}
    assert block.expanded().subs(point) == expected.subs(point)


def test_vector_helpers_are_the_3_vector_algebra():
    u, v = (a, b, c), (x, y, sp.Integer(2))
    assert sp.Matrix(cross(u, v)) == sp.Matrix(u).cross(sp.Matrix(v))
    assert sp.Matrix(cross_z(u)) == sp.Matrix(u).cross(sp.Matrix([0, 0, 1]))
    assert add(u, v, ZERO3) == (a + x, b + y, c + 2)
    assert sub(u, v) == (a - x, b - y, c - 2)
    assert scale(0, u) == ZERO3 and scale(1, u) == u and scale(3, u) == (3 * a, 3 * b, 3 * c)
    R = ((1, 0, 0), (0, sp.cos(x), -sp.sin(x)), (0, sp.sin(x), sp.cos(x)))
    assert sp.Matrix(matvec(R, u)) == sp.Matrix(R) * sp.Matrix(u)
    assert sp.Matrix(matTvec(R, u)) == sp.Matrix(R).T * sp.Matrix(u)


def test_floated_constants_and_operation_counts():
    quarter = floated(a * sp.Rational(1, 4) + 3)
    assert quarter.coeff(a).is_Float and float(quarter.coeff(a)) == 0.25
    assert quarter.subs(a, 0) == 3 and quarter.subs(a, 0).is_Integer   # integers stay
    assert floated(x ** 2) == x ** 2                   # integer powers stay
    assert count_operations([a * b + c, x]) == 2
    t = sp.Symbol("t", real=True)
    block = CSEBlock(((t, a * b),), sp.ImmutableMatrix([t + c]))
    assert block.operations() == 2
    assert symbols_read(block.assignments, block.outputs) == {a, b, c, t}
