"""robodyn's safe expression parser: plain syntax, LaTeX from the seed, hostile answers.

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
from robodyn.solvers.expressions.parser import FUNCTIONS, Limits, parse_expression

NAMES = ("m m1 m2 m3 g a b c h R L1 L3 l3 x y z n s2 c2 c3 s3 d1 d1_dot d1_ddot theta2 "
         "theta2_dot theta2_ddot theta3 Ix3 Ixx1 Iz2 L3 Le").split()
S = {name: sp.Symbol(name, real=True) for name in NAMES}
m, m1, m2, m3, g, a, b, c, h, R, x, y = (S[k] for k in "m m1 m2 m3 g a b c h R x y".split())
theta2, theta2_dot, theta2_ddot = S["theta2"], S["theta2_dot"], S["theta2_ddot"]
d1, d1_dot, d1_ddot = S["d1"], S["d1_dot"], S["d1_ddot"]


def parse(text, symbols=S, **options):
    return parse_expression(text, symbols, **options)


def error_of(text, symbols=S, **options) -> ExpressionError:
    with pytest.raises(ExpressionError) as caught:
        parse_expression(text, symbols, **options)
    return caught.value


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
    assert set(FUNCTIONS) == {"sin", "cos", "tan", "sqrt", "exp"}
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


# -- LaTeX ----------------------------------------------------------------------------------

def test_latex_subscripts_become_plain_names():
    names = {k: sp.Symbol(k) for k in ("m1", "L3", "Ixx1", "Ix3", "x", "Iz2", "theta")}
    assert parse(r"m_1 + L_{3} + I_{xx1} + I_{x_3} + I_{z_2}", names) == \
        sum(names[k] for k in ("m1", "L3", "Ixx1", "Ix3", "Iz2"))
    assert parse(r"\theta", names) == names["theta"]


def test_latex_dots_are_time_derivatives():
    assert parse(r"\dot{\theta}_2") == theta2_dot
    assert parse(r"\dot{\theta_2}") == theta2_dot
    assert parse(r"\dot \theta_2") == theta2_dot
    assert parse(r"\ddot{d}_1") == d1_ddot
    assert parse(r"\ddot{\theta}_{2} + \dot{d_1}") == theta2_ddot + d1_dot


def test_latex_fractions_powers_and_roots():
    assert parse(r"\frac{3}{10} m R^{2}") == sp.Rational(3, 10) * m * R**2
    assert parse(r"\dfrac{a}{b} + \tfrac12") == a / b + sp.Rational(1, 2)
    assert parse(r"\sqrt{x} + \sqrt[3]{y}") == sp.sqrt(x) + y**sp.Rational(1, 3)
    assert parse(r"x^{-2}") == x**-2
    assert parse(r"\left( a + b \right)^2 \cdot c") == (a + b)**2 * c
    assert parse(r"a \times b \, c\; h") == a * b * c * h
    assert parse(r"{a + b} c") == (a + b) * c


def test_latex_functions_with_and_without_parentheses():
    assert parse(r"\sin(\theta_2)") == sp.sin(theta2)
    assert parse(r"\cos\theta_2 \sin \theta_2") == sp.cos(theta2) * sp.sin(theta2)
    assert parse(r"\sin^{2}(\theta_2) + \cos^2 \theta_2") == sp.sin(theta2)**2 + sp.cos(theta2)**2
    assert parse(r"\exp{x}") == sp.exp(x)
    assert parse(r"\cos 2\theta_2 + \sin x y") == sp.cos(2 * theta2) + sp.sin(x) * y
    assert "inverse" in error_of(r"\sin^{-1} x").message
    assert "unsupported" in error_of(r"\ln x").message


def test_seed_torque_term_in_latex():
    # Part of tau_2 of the seed's exercise 10, written with \sin instead of s_2
    text = r"-m_3 (L_3 + l_3) \ddot{\theta}_2 \sin(\theta_2)"
    assert parse(text) == -m3 * (S["L3"] + S["l3"]) * theta2_ddot * sp.sin(theta2)


def test_letter_runs_are_known_names_or_products_of_one_letter_symbols():
    # The seed writes -\frac{1}{4}mab and g c_2 without spaces
    assert parse(r"-\frac{1}{4}mab") == -m * a * b / 4
    assert parse(r"gc_2 - \dot{d}_1 s_2") == g * S["c2"] - d1_dot * S["s2"]
    assert parse(r"\frac{1}{2}mR^2") == m * R**2 / 2        # the power binds to R only
    known = {"mgl": sp.Symbol("mgl"), "m": m, "g": g}
    assert parse(r"\frac{mgl}{2}", known) == sp.Symbol("mgl") / 2
    assert "unknown symbol 'mgq'" in error_of(r"\frac{mgq}{2}").message


def test_prism_inertia_about_frame_1_from_the_seed():
    # Exercise 8 of the seed (eq. 73): I^1 of a prism with edges a, b, c
    text = (r"\begin{pmatrix} \frac{1}{3}m(a^2+c^2) & -\frac{1}{4}mab & -\frac{1}{4}mbc \\ "
            r"-\frac{1}{4}mab & \frac{1}{3}m(b^2+c^2) & -\frac{1}{4}mac \\ "
            r"-\frac{1}{4}mbc & -\frac{1}{4}mac & \frac{1}{3}m(a^2+b^2) \end{pmatrix}")
    third, quarter = sp.Rational(1, 3), sp.Rational(1, 4)
    expected = sp.Matrix([
        [third * m * (a**2 + c**2), -quarter * m * a * b, -quarter * m * b * c],
        [-quarter * m * a * b, third * m * (b**2 + c**2), -quarter * m * a * c],
        [-quarter * m * b * c, -quarter * m * a * c, third * m * (a**2 + b**2)]])
    result = parse(text)
    assert isinstance(result, sp.ImmutableMatrix) and result.shape == (3, 3)
    assert (result - expected).expand() == sp.zeros(3, 3)


def test_cone_inertia_about_frame_2_from_the_seed():
    # Exercise 9 of the seed (eq. 123), with \left( \right) around R^2/4 + h^2
    text = (r"\begin{pmatrix} \frac{3}{10}mR^2 & 0 & 0 \\ 0 & \frac{3}{5}m\left(\frac{R^2}{4}"
            r" + h^2\right) & 0 \\ 0 & 0 & \frac{3}{5}m\left(\frac{R^2}{4} + h^2\right) \end{pmatrix}")
    iyy = sp.Rational(3, 5) * m * (R**2 / 4 + h**2)
    assert parse(text) == sp.diag(sp.Rational(3, 10) * m * R**2, iyy, iyy)


def test_latex_column_vectors_and_transposes():
    column = parse(r"\begin{pmatrix} \frac{1}{2}b \\ \frac{1}{2}a \\ \frac{1}{2}c \end{pmatrix}")
    assert column == sp.ImmutableMatrix([b / 2, a / 2, c / 2]) and column.shape == (3, 1)
    assert parse(r"\begin{bmatrix} a & b & c \end{bmatrix}^{T}") == sp.ImmutableMatrix([a, b, c])
    assert parse(r"\left[ \begin{matrix} a \\ b \end{matrix} \right]") == sp.ImmutableMatrix([a, b])
    assert parse(r"\left[ a, b \right]") == sp.ImmutableMatrix([a, b])
    assert parse(r"\left[ a + b \right] c") == (a + b) * c       # brackets group in LaTeX
    assert "match" in error_of(r"\begin{pmatrix} a \end{bmatrix}").message
    assert "entries" in error_of(r"\begin{pmatrix} a & b \\ c \end{pmatrix}").message
    assert "whole" in error_of(r"2 \begin{pmatrix} a \\ b \end{pmatrix}").message


def test_seed_numeric_inertia_entry():
    # I^1_xx of the cone in the seed: 7.0686 \times 10^6 g mm^2
    assert parse(r"7.0686 \times 10^6") == 7068600


def test_unicode_spellings():
    assert parse("θ2_dot·2 − x²") == 2 * theta2_dot - x**2
    assert parse("x²³ + y⁻¹") == x**23 + 1 / y
    assert error_of("2·ж").position == 2
    assert parse("2π", {}) == 2 * sp.pi
    assert parse(r"\frac{θ₂}{2}") == theta2 / 2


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
