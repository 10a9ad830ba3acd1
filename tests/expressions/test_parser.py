"""robodyn's safe expression parser: plain syntax, vectors and matrices, exercise mode.

LaTeX input is in test_latex_input.py, hostile input in test_parser_limits.py.

Expected values are built by hand with sympy constructors, or taken from sympy's own
printers (``str`` and ``latex``), never from the parser under test.
"""

from __future__ import annotations

import pytest
import sympy as sp

from robodyn.solvers.expressions.parser import FUNCTIONS, parse_expression

from support.parser_symbols import (S, a, b, c, d1_ddot, error_of, g, h, m, m1, m2, m3, parse,
                                    R, theta2, theta2_ddot, theta2_dot, x, y)


# -- numbers ------------------------------------------------------------------------------

def test_a_decimal_means_its_exact_value():
    assert parse("0.15") == sp.Rational(3, 20)
    assert parse("1e-3") == sp.Rational(1, 1000)
    assert parse("2.5E2") == 250
    assert parse(".5") == sp.Rational(1, 2)
    assert parse("6.02214076e23") == sp.Integer(602214076) * 10**15
    mixed = parse("0.1*x + 2.5e-1*y")
    assert mixed == x / 10 + y / 4
    assert not mixed.atoms(sp.Float)


def test_scientific_exponent_needs_digits_else_e_is_a_symbol():
    e = sp.Symbol("e")
    assert parse("2e", {"e": e}) == 2 * e
    assert parse("2e3x", S) == 2000 * x


# -- operators ----------------------------------------------------------------------------

def test_precedence_and_associativity():
    assert parse("1 + 2*3") == 7
    assert parse("2^3^2") == 512            # right-associative: 2^(3^2)
    assert parse("2**3**2") == 512
    assert parse("-x**2") == -(x**2)        # not (-x)**2
    assert parse("(-x)^2") == x**2
    assert parse("a/b/c") == a / (b * c)
    assert parse("a - b - c") == a - b - c
    assert parse("2^-1") == sp.Rational(1, 2)
    assert parse("x^-2") == x**-2
    assert parse("2^-3^2") == sp.Rational(1, 2**9)
    assert parse("--x") == x and parse("+-+x") == -x
    assert parse("pi/2") == sp.pi / 2


def test_implicit_multiplication_by_space_or_number():
    assert parse("2 m3 g") == 2 * m3 * g
    assert parse("2(a+b)") == 2 * (a + b)
    assert parse("2x") == 2 * x
    assert parse("(a+b)(a-b)") == (a + b) * (a - b)
    assert parse("m1 g") == m1 * g
    assert parse("m (a + b)") == m * (a + b)
    assert parse("2x^2") == 2 * x**2
    assert parse("a/2b") == a * b / 2      # juxtaposition has the precedence of '*'


def test_glued_names_are_one_unknown_symbol():
    error = error_of("m3g")
    assert "unknown symbol 'm3g'" in error.message
    assert error.position == 0
    assert "m3*g" in error.message          # the hint names the product it could be
    later = error_of("2*m1 + m3g")
    assert later.position == 7


def test_plain_textbook_subscript_reads_as_the_exercise_symbol():
    # students write m_1 for m1 and theta_2_dot for theta2_dot without LaTeX
    assert parse("m_1*g") == m1 * g
    assert parse("theta_2_dot") == theta2_dot
    assert "unknown symbol 'q_9'" in error_of("q_9").message


def test_functions_must_be_called_and_known():
    assert parse("sin(theta2)") == sp.sin(theta2)
    assert parse("sqrt(x) + exp(y) + tan(x) + cos (x)") == \
        sp.sqrt(x) + sp.exp(y) + sp.tan(x) + sp.cos(x)
    assert set(FUNCTIONS) == {"sin", "cos", "tan", "sqrt", "exp", "sign", "sgn"}
    assert parse("sgn(x)") == parse("sign(x)") == sp.sign(x)   # Coulomb friction's sgn(q̇)
    assert "unknown function 'foo'" in error_of("foo(x)").message
    assert "unknown function" in error_of("m(a+b)").message   # plain: name( is a call
    assert error_of("sin x").position == 4
    assert "one argument" in error_of("sin(x, y)").message


def test_number_right_after_an_operand_is_an_error():
    assert error_of("x 2").position == 2
    assert error_of("(a+b)3").position == 5


def test_torque_of_joint_1_from_the_answer_contract():
    # The answer-file contract's example answer for u05-e10 tau.1 (prismatic joint 1 of the seed's robot)
    text = ("(m1+m2+m3)*d1_ddot - m3*(L3+l3)*(theta2_ddot*sin(theta2) "
            "+ theta2_dot**2*cos(theta2))")
    expected = (m1 + m2 + m3) * d1_ddot - m3 * (S["L3"] + S["l3"]) * (
        theta2_ddot * sp.sin(theta2) + theta2_dot**2 * sp.cos(theta2))
    assert parse(text) == expected


# -- vectors and matrices -----------------------------------------------------------------

def test_plain_vectors_are_columns_and_nested_lists_are_rows():
    assert parse("[a, b, c]") == sp.ImmutableMatrix([a, b, c])
    assert parse("[a, b, c]").shape == (3, 1)
    assert parse("[[1,0],[0,1]]") == sp.eye(2)
    assert isinstance(parse("[[1,0],[0,1]]"), sp.ImmutableMatrix)
    assert parse("([x, y])") == sp.ImmutableMatrix([x, y])
    transposed = parse("[[a, b, c]]^T")
    assert transposed == sp.ImmutableMatrix([a, b, c])
    assert isinstance(transposed, sp.ImmutableMatrix)


def test_cone_inertia_about_frame_1_in_plain_syntax():
    text = "[[3*m*R**2/20 + m*h**2/10, 0, 0], [0, 3*m*R**2/20 + m*h**2/10, 0], [0, 0, 3*m*R**2/10]]"
    ixx = sp.Rational(3, 20) * m * R**2 + m * h**2 / 10
    assert parse(text) == sp.diag(ixx, ixx, sp.Rational(3, 10) * m * R**2)


@pytest.mark.parametrize("text, message", [
    ("[[1, 0], [0]]", "entries"),
    ("[[[1]]]", "two levels"),
    ("[]", "empty"),
    ("[[]]", "empty"),
    ("2*[a, b]", "whole"),
    ("[a, b] + 1", "whole"),
    ("[a, [b]]", "two levels"),
    ("[a, b,]", "unexpected"),
])
def test_malformed_matrices_are_rejected(text, message):
    assert message in error_of(text).message


def test_ragged_row_error_points_at_the_row():
    assert error_of("[[1, 0], [0]]").position == 9



# -- exercise mode ----------------------------------------------------------------------

def test_exercise_formulas_create_each_new_symbol_once():
    created = []

    def new_symbol(name):
        created.append(name)
        return sp.Symbol(name, positive=True)

    value = parse_expression("m*g*l + m*l**2/3", new_symbol=new_symbol)
    M, G, L = (sp.Symbol(k, positive=True) for k in "mgl")
    assert value == M * G * L + M * L**2 / 3
    assert created == ["m", "g", "l"]
    assert parse_expression(r"\frac{mgl}{2}", new_symbol=sp.Symbol) == sp.Symbol("mgl") / 2
    assert parse_expression("pi*r**2", {"r": x}, new_symbol=new_symbol) == sp.pi * x**2


def test_e_and_i_are_ordinary_symbols():
    names = {k: sp.Symbol(k) for k in ("e", "E", "I")}
    assert parse("e + E + I", names) == sum(names.values())
    assert "unknown symbol 'I'" in error_of("I", {}).message
