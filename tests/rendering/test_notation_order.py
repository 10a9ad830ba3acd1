"""The teacher's order of terms, the same in every format: (z − h), b² − a², positive terms
first, a product's minus taken into one of its sums, sines and cosines before joint rates."""

from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve
from robodyn.templates.layout import EntryNamer, break_form
from robodyn.templates.notation import LatexPrinter, latex, unicode
from robodyn.templates.notation_rules import sign_absorbed
from robodyn.templates.rendering import render_solution

COURSE = Path(__file__).resolve().parents[2] / "exercises" / "course"
a, b, h, z, m, rho = sp.symbols("a b h z m rho", positive=True)


def test_a_sum_opens_with_a_positive_term():
    assert latex((z - h) ** 2) == r"\left(z - h\right)^{2}"
    assert unicode(b**2 - a**2).splitlines()[-1].split() == ["b", "-", "a"]
    assert latex(b**2 - a**2) == "b^{2} - a^{2}"


def test_a_product_takes_its_minus_into_a_sum_of_mixed_signs():
    tube = -sp.pi * h * rho * (a - b) * (a + b)          # sympy's factor() of the tube's mass
    assert latex(tube) == r"\pi h \rho \left(b - a\right) \left(a + b\right)"
    assert unicode(tube) == "π⋅h⋅ρ⋅(b - a)⋅(a + b)"
    assert sp.expand(sign_absorbed(tube) - tube) == 0
    assert latex(-m / (sp.pi * h * (a - b) * (a + b))) == \
        r"\frac{m}{\pi h \left(b - a\right) \left(a + b\right)}"
    # no sum to take it: the minus stays; a sum of one sign is not turned around
    assert latex(-rho * a * b) == r"- a b \rho"
    assert latex(-m * (a + b)) == r"- m \left(a + b\right)"
    # a term of a sum keeps its minus (the sum prints it)
    assert latex(h - 2 * m * (a - b) * (a + b)) == \
        r"h - 2 m \left(a - b\right) \left(a + b\right)"


def test_an_integrand_takes_the_minus_and_needs_no_parentheses():
    integral = sp.Integral(-sp.pi * rho * (a - b) * (a + b), (z, -h / 2, h / 2))
    assert latex(integral).endswith(r"\pi \rho \left(b - a\right) \left(a + b\right)\, dz")


def test_broken_lines_keep_positive_terms_first():
    t2, t3, t2dd, d1dd = sp.symbols("theta2 theta3 theta2_ddot d1_ddot")
    L3, l3, m3, g, Ix3 = sp.symbols("L3 l3 m3 g Ix3", positive=True)
    # exercise 10's beta_1: sympy puts the negative term first
    beta = (-m3 * l3 * d1dd * sp.sin(t2) * sp.sin(t3) + m3 * g * l3 * sp.cos(t2) * sp.sin(t3)
            + (Ix3 + m3 * l3 * (L3 + l3)) * t2dd * sp.sin(t3))
    printer = LatexPrinter({"joint_indices": {t2: "2", t3: "3"}})
    lines = break_form(beta, printer, EntryNamer(), 30).lines
    assert len(lines) > 1
    assert not lines[0].startswith("-")
    assert lines[-1].startswith("- m_{3} l_{3} s_{2} s_{3} \\ddot{d}_{1}")


@pytest.fixture(scope="module")
def tube():
    return solve(load_exercise(COURSE / "c03-tube.yaml"))


@pytest.mark.parametrize("fmt", ["text", "md", "tex", "html"])
def test_the_tube_reads_b_minus_a_in_every_format(tube, fmt):
    doc = render_solution(tube, fmt, "en")
    minus = {"text": "-", "md": "-", "tex": "-", "html": "\u2212"}[fmt]
    if fmt == "html":
        assert "<mi>b</mi><mo>\u2212</mo><mi>a</mi>" in doc
        assert "<mi>a</mi><mo>\u2212</mo><mi>b</mi>" not in doc
    else:
        assert f"b {minus} a" in doc
        assert f"(a {minus} b)" not in doc and rf"\left(a {minus} b\right)" not in doc
