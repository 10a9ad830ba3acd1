"""robodyn's expression parser on hostile input: limits, tripwires, fuzzing.

Expected values are built by hand with sympy constructors, or taken from sympy's own
printers (``str`` and ``latex``), never from the parser under test.
"""

from __future__ import annotations

import builtins
import os

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings, strategies as st

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.parser import Limits, parse_expression

from support.parser_symbols import (S, a, b, c, error_of, m1, parse, theta2, x, y)



# -- limits and hostile input ------------------------------------------------------------

class _Tripwire(Exception):
    pass


@pytest.fixture
def tripwires(monkeypatch):
    """Make eval/exec/os.system and importing os/subprocess fail loudly during the test."""
    real_import = builtins.__import__
    calls = []

    def guarded_import(name, *args, **kwargs):
        if name.split(".")[0] in ("os", "subprocess", "posix", "shutil"):
            calls.append(name)
            raise _Tripwire(name)
        return real_import(name, *args, **kwargs)

    def trip(*args, **kwargs):
        calls.append(args)
        raise _Tripwire(args)

    monkeypatch.setattr(builtins, "__import__", guarded_import)
    monkeypatch.setattr(builtins, "eval", trip)
    monkeypatch.setattr(builtins, "exec", trip)
    monkeypatch.setattr(os, "system", trip)
    return calls


HOSTILE = [
    "__import__('os').system('echo pwned')",
    "__import__",
    "().__class__.__bases__[0]",
    "x.__class__",
    "lambda: 1",
    "exec('1')",
    "eval(x)",
    "9**9**9**9",
    "2**99999",
    "2**(10**5)",
    "((2**100)**100)**100",
    "x" * 100_000,
    "(" * 5000 + "x" + ")" * 5000,
    "[" * 5000,
    "sin(" * 3000,
    "\\frac{" * 3000,
    "1e999999",
    "1e-999999",
    "0e9999999999",
    "9" * 2000,
    "0x10",
    "0b101",
    "a\x00b",
    "\x00",
    "x; y",
    "x = 1",
    "x @ y",
    "'x'",
    '"x"',
    "x # comment",
    "`x`",
    "x!",
    "}",
    r"\input{/etc/passwd}",
    r"\def\x{1}",
    r"\frac{1}",
    "ж",
    "x\u200by",
    "",
    "   ",
    "1/0",
    "0^-1",
    "tan(pi/2)",
    "x/(x - x)",
]


def test_tripwires_are_live(tripwires):
    # The sentinel below would catch the parser reaching for Python's evaluator or a shell
    with pytest.raises(_Tripwire):
        eval("1")
    with pytest.raises(_Tripwire):
        os.system("true")
    assert len(tripwires) == 2


@pytest.mark.parametrize("text", HOSTILE, ids=lambda t: repr(t[:30]))
def test_hostile_answers_raise_and_never_execute(text, tripwires):
    with pytest.raises(ExpressionError):
        parse_expression(text, S)
    assert tripwires == []


def test_hostile_deep_nesting_is_refused_by_the_depth_limit_not_the_stack():
    roomy = Limits(max_length=1_000_000)
    for text in ("(" * 5000 + "x" + ")" * 5000, "[" * 5000, "sin(" * 3000,
                 "\\frac{" * 3000, "\\sin " * 3000 + "x", "-(" * 5000 + "x" + ")" * 5000,
                 "x^(" * 3000 + "x" + ")" * 3000):
        error = error_of(text, limits=roomy)
        assert "nested too deeply" in error.message or "never closed" in error.message, text[:20]
    assert error_of("(" * 5000 + "x" + ")" * 5000, limits=roomy).position == 100


def test_nesting_up_to_the_limit_is_accepted():
    assert parse("(" * 100 + "x" + ")" * 100) == x
    assert parse("\\frac{" * 100 + "x" + "}{2}" * 100) == x / 2**100
    assert "nested" in error_of("(" * 101 + "x" + ")" * 101).message
    assert parse("((x))", limits=Limits(max_depth=2)) == x
    assert "nested" in error_of("(((x)))", limits=Limits(max_depth=2)).message


def test_length_limit_is_checked_before_reading():
    error = error_of("x" * 100_000)
    assert "longer than 10000" in error.message and error.position == 10_000
    assert parse("x+" * 999 + "x") == 1000 * x


def test_exponent_limit():
    assert parse("x**100") == x**100
    assert parse("99**100") == sp.Integer(99)**100
    assert "exponent" in error_of("x**101").message
    assert "exponent" in error_of("x^(-101)").message
    assert error_of("2**99999").position == 1
    assert parse("x**n") == x**S["n"]
    assert "exponent" in error_of("x^6", limits=Limits(max_exponent=5)).message


def test_nested_powers_are_bounded_by_their_combined_exponent():
    # sympy folds (x^99)^99 into x^9801: each literal is under the limit, their product is not
    for text in ("(x^99)^99", "((x^99)^99)^99", "((m1/2-a/2)^99)^99", "((a*b)^60)^2", "(x^-99)^-99"):
        error = error_of(text)
        assert "combined exponent" in error.message and "larger than 100" in error.message, text
    assert parse("(x^10)^10") == x**100
    assert parse("(x^50)^2") == x**100
    assert parse("((a*b)^50)^2") == a**100 * b**100


def test_term_limit_counts_nodes_as_they_are_built():
    assert "too large" in error_of("x+" * 2500 + "x").message
    assert parse("a*b + c", limits=Limits(max_terms=5)) == a * b + c
    assert "too large" in error_of("a*b + c*h", limits=Limits(max_terms=5)).message


def test_numbers_folded_by_sympy_stay_bounded():
    assert "too large" in error_of("((2**100)**100)**100").message
    assert "too large" in error_of("*".join(["(7**100)"] * 40)).message


def test_non_text_input_is_an_expression_error():
    for value in (3, 2.5, None, ["x"], b"x"):
        with pytest.raises(ExpressionError):
            parse_expression(value, S)


def test_invalid_limits_are_a_programming_error():
    with pytest.raises(ValueError):
        Limits(max_depth=0)
    with pytest.raises(ValueError):
        Limits(max_depth=10_000)


# -- fuzzing ------------------------------------------------------------------------------

PIECES = ["x", "y", "m1", "theta2", "2", "0.5", "1e3", "(", ")", "[", "]", ",", "+", "-", "*",
          "/", "^", "**", " ", "sin(", "sqrt(", "pi", "\\frac{", "{", "}", "_", "_{", "\\dot{",
          "\\theta", "\\sin", "\\left(", "\\right)", "&", "\\\\", "\\begin{pmatrix}",
          "\\end{pmatrix}", "0", "9", ".", "e", "^{", "\\cdot", "θ", "−"]


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(alphabet=st.characters(min_codepoint=0, max_codepoint=0x3FF), max_size=40))
def test_random_text_parses_or_raises_expression_error(text):
    _parses_or_raises(text)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(PIECES), max_size=30).map("".join))
def test_random_token_soup_parses_or_raises_expression_error(text):
    result = _parses_or_raises(text)
    assert result is None or not result.atoms(sp.Float)


def _parses_or_raises(text):
    """A sympy object, or None after an ExpressionError that points inside the text."""
    try:
        result = parse_expression(text, S)
    except ExpressionError as error:
        assert error.position is None or 0 <= error.position <= len(text)
        return None
    assert isinstance(result, sp.Basic)
    return result


_ATOMS = st.sampled_from([x, y, m1, theta2, sp.Integer(2), sp.Integer(3), sp.Rational(3, 4),
                          sp.pi, sp.Integer(-5)])


def _expressions():
    def extend(child):
        some = st.lists(child, min_size=2, max_size=4)
        exponents = st.sampled_from([2, 3, -1, -2, sp.Rational(1, 2), sp.Rational(-3, 2)])
        return st.one_of(
            some.map(lambda terms: sp.Add(*terms)), some.map(lambda factors: sp.Mul(*factors)),
            st.tuples(child, child).map(lambda pair: pair[0] / pair[1]),
            st.tuples(child, exponents).map(lambda pair: pair[0] ** pair[1]),
            child.map(sp.sin), child.map(sp.cos), child.map(sp.tan), child.map(sp.sqrt),
            child.map(lambda e: -e))
    return st.recursive(_ATOMS, extend, max_leaves=16)


@settings(max_examples=200, deadline=None)
@given(_expressions())
def test_sympy_printed_expressions_read_back_the_same(expr):
    # sympy's own printers are the independent oracle: str() is plain syntax, latex() is LaTeX
    printable = {sp.sin, sp.cos, sp.tan, sp.exp}
    if expr.has(sp.zoo, sp.nan, sp.I) or len(str(expr)) > 1500 or any(
            f.func not in printable for f in expr.atoms(sp.Function)):
        return   # outside the answer language (sqrt(-5) is 5**(1/2)*I, cos(I) is cosh(1))
    # the same value; the tree may differ in how sympy distributes a sign (-(x+y)/x vs (-x-y)/x)
    for text in (str(expr), sp.latex(expr)):
        back = parse(text)
        assert back == expr or sp.simplify(back - expr) == 0, text
