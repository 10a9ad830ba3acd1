"""The printers print each sub-expression once, and what they print is unchanged by it."""

import subprocess
import sys

import sympy as sp
from sympy.printing.pretty.pretty import PrettyPrinter

from robodyn.templates.notation import LatexPrinter, UnicodePrinter
from robodyn.templates.printer_memo import pretty_product

a, b, m, x, t2, t3 = sp.symbols("a b m x theta2 theta3")
JOINTS = {"joint_indices": {t2: "2", t3: "3"}}
MINUS_PRODUCT = -m * (a - b)          # alone: m (b - a); as a term of a sum it keeps its minus
EXPRESSIONS = [
    MINUS_PRODUCT,
    x + MINUS_PRODUCT,
    sp.sqrt(MINUS_PRODUCT),
    # the very same product inside a root and as a term: inside it prints as a term too
    sp.Add(x, sp.sqrt(MINUS_PRODUCT), MINUS_PRODUCT, evaluate=False),
    (x + MINUS_PRODUCT) * sp.cos(t2 + t3) - sp.Rational(3, 2) * m * a ** 2 / b,
    sp.ImmutableMatrix([[MINUS_PRODUCT, x - a], [sp.sin(t2) * m - 2 * b, -x / (a - b)]]),
]


def _fresh_latex(expr):
    return LatexPrinter(JOINTS).doprint(expr)


def test_one_latex_printer_prints_as_a_fresh_one_in_any_order():
    fresh = [_fresh_latex(e) for e in EXPRESSIONS]
    assert fresh[0] == "m \\left(b - a\\right)" and fresh[1] == "x - m \\left(a - b\\right)"
    assert fresh[2] == "\\sqrt{m \\left(b - a\\right)}"
    assert fresh[3] == "x + \\sqrt{- m \\left(a - b\\right)} - m \\left(a - b\\right)"
    for order in (EXPRESSIONS, EXPRESSIONS[::-1]):
        printer = LatexPrinter(JOINTS)
        printed = dict((e, printer.doprint(e)) for e in order)
        assert [printed[e] for e in EXPRESSIONS] == fresh
        assert [printer.doprint(e) for e in EXPRESSIONS] == fresh      # all from the memo


def test_a_latex_print_seen_before_is_not_printed_again(monkeypatch):
    printer = LatexPrinter(JOINTS)
    expr = EXPRESSIONS[4]
    first = printer.doprint(expr)
    calls = []
    monkeypatch.setattr(LatexPrinter, "_print_Mul",
                        lambda self, e: calls.append(e) or "never")
    assert printer.doprint(expr) == first and calls == []
    assert LatexPrinter(JOINTS).doprint(expr) != first      # a new printer prints anew


def test_one_unicode_printer_prints_as_a_fresh_one_and_hands_out_copies():
    fresh = [UnicodePrinter(JOINTS).doprint(e) for e in EXPRESSIONS]
    printer = UnicodePrinter(JOINTS)
    for expr in EXPRESSIONS[::-1]:
        form = printer._print(expr)
        form.baseline += 5                     # what sympy does to forms it is given
        form.picture.append("garbage")
    assert [printer.doprint(e) for e in EXPRESSIONS] == fresh
    assert fresh[4].count("\n") == 3 and "c₂₃" in fresh[4]


def test_the_terminal_product_is_sympys_own():
    printer = UnicodePrinter()
    printer._settings["order"] = "none"
    products = [sp.Mul(sp.Rational(-3, 2), a, b ** -2, evaluate=False),
                sp.Mul(sp.S.One, x, evaluate=False), sp.Mul(-1, x, a, evaluate=False),
                sp.Mul(a, sp.Pow(b, sp.Rational(-1, 2)), x ** -1, evaluate=False),
                sp.Mul(a, 2, evaluate=False), sp.Mul(a, b, evaluate=False)]
    for product in products:
        ours = pretty_product(printer, product)
        theirs = PrettyPrinter._print_Mul(printer, product)
        assert (str(ours), ours.baseline, ours.binding) == \
            (str(theirs), theirs.baseline, theirs.binding), product


def test_printing_for_the_terminal_leaves_sympy_physics_unimported():
    code = ("import sys, sympy as sp; from robodyn.templates.notation import unicode; "
            "a, b = sp.symbols('a b'); print(unicode(3 * a * b / (a - b) ** 2)); "
            "print('sympy.physics.units' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert done.stdout.split("\n")[-2] == "False" and "3⋅a⋅b" in done.stdout
