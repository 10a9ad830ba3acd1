"""robodyn's expression parser on LaTeX input (the seed's formulas) and Unicode spellings.

Expected values are built by hand with sympy constructors, never from the parser under test.
"""

from __future__ import annotations

import sympy as sp


from support.parser_symbols import (S, a, b, c, d1_ddot, d1_dot, error_of, g, h, m, m3, parse, R,
                                    theta2, theta2_ddot, theta2_dot, x, y)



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
