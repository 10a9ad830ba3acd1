"""The reader's first stages on their own: Unicode normalisation, the plain and LaTeX lexers,
and the one Greek table every stage shares."""

import pytest
import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.greek import GREEK, GREEK_UNICODE, PARSER_NAMES, UNICODE_NAMES
from robodyn.solvers.expressions.lexer import is_latex, tokenize
from robodyn.solvers.expressions.tokens import FUNCTION_NAMES, Name
from robodyn.solvers.expressions.parser import parse_expression
from robodyn.solvers.expressions.unicode_input import normalize
from robodyn.templates.notation import latex


def kinds(text):
    tokens, _ = tokenize(text)
    return [token.kind for token in tokens]


def test_plain_text_splits_into_names_numbers_and_operators():
    tokens, latex = tokenize("2*m3*g*cos(theta2) + theta2_dot**2")
    assert latex is False
    assert str(tokens[0].value) == "2"
    names = [t.value.full for t in tokens if isinstance(t.value, Name)]
    assert names == ["m3", "g", "theta2", "theta2_dot"]
    assert [t.value for t in tokens if t.kind != tokens[1].kind and t.value == "cos"] == ["cos"]
    # offsets in the original text; the stream ends with an EOF token after the last character
    assert tokens[-2].pos == len("2*m3*g*cos(theta2) + theta2_dot**") and tokens[-1].kind == "EOF"


def test_a_space_before_a_bracket_is_recorded_so_the_parser_can_multiply():
    spaced, _ = tokenize("m (a+b)")
    tight, _ = tokenize("m(a+b)")
    assert spaced[1].space is True and tight[1].space is False


def test_latex_is_recognised_by_its_marks_and_reads_dots_as_suffixes():
    assert is_latex(r"\frac{1}{2}") and is_latex("m_{1}") and not is_latex("m_1 + 2")
    tokens, latex = tokenize(r"\ddot{d}_1 + \theta_{2}")
    assert latex is True
    names = [t.value.full for t in tokens if isinstance(t.value, Name)]
    assert names == ["d1_ddot", "theta2"]


def test_unicode_spellings_become_ascii_and_keep_their_offsets():
    normal, origin = normalize("θ₂ · m²", latex=False)
    assert normal.replace(" ", "").startswith("theta2*m^2")
    assert origin[0] == 0 and origin[-1] == len("θ₂ · m²")
    assert normalize("m1", latex=False) == ("m1", [0, 1, 2])


def test_an_unknown_character_is_a_located_error():
    with pytest.raises(ExpressionError) as caught:
        tokenize("m ? 2")
    assert caught.value.position == 2


def test_one_greek_table_serves_lexer_printer_and_terminal():
    assert GREEK == tuple(GREEK_UNICODE) and len(set(GREEK_UNICODE.values())) == len(GREEK_UNICODE)
    assert UNICODE_NAMES["θ"] == "theta" and UNICODE_NAMES["ω"] == "omega"
    assert PARSER_NAMES["varphi"] == "phi" and PARSER_NAMES["theta"] == "theta"
    # every letter the reader accepts is one the printer can write back
    for letter, name in UNICODE_NAMES.items():
        assert name in GREEK_UNICODE and letter in GREEK_UNICODE.values()
    assert FUNCTION_NAMES == {"sin", "cos", "tan", "sqrt", "exp", "sign", "sgn"}


@pytest.mark.parametrize("suffix", ["", "2", "_dot", "2_ddot"])
@pytest.mark.parametrize("name", [name for name in GREEK if name != "pi"])
def test_every_greek_symbol_survives_print_then_parse(name, suffix):
    # \vartheta would be read as theta and \Pi refused: those symbols print as their names
    symbol = sp.Symbol(name + suffix)
    printed = latex(symbol)
    assert parse_expression(printed, {symbol.name: symbol}) == symbol, printed


def test_variants_and_unread_capitals_print_as_their_names():
    assert latex(sp.Symbol("vartheta")) == "vartheta"
    assert latex(sp.Symbol("Pi2")) == "Pi_{2}"
    assert latex(sp.Symbol("varphi_dot")) == r"\dot{varphi}"
    assert latex(sp.Symbol("theta2")) == r"\theta_{2}" and latex(sp.Symbol("Phi")) == r"\Phi"


def test_pi_is_the_constant_both_ways():
    # the reader keeps the name pi for the constant, so \pi is the constant whatever the table
    assert latex(sp.pi) == r"\pi"
    assert parse_expression(r"\pi", {"pi": sp.Symbol("pi")}) == sp.pi
