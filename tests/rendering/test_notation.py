"""The textbook notation of the printer (seed Unit 05 conventions); line breaking is in
test_layout.py."""

import sympy as sp

from robodyn.solvers.unevaluated import cross, plus, times
from robodyn.templates.notation import joint_indices, latex, symbol_latex, unicode

theta1, theta2, theta3 = sp.symbols("theta1 theta2 theta3", real=True)
d1 = sp.Symbol("d1", real=True)
JOINTS = joint_indices((d1, theta2, theta3))
m3, g, L3, l3 = sp.symbols("m3 g L3 l3", positive=True)
theta2_dot, theta3_dot = sp.symbols("theta2_dot theta3_dot", real=True)
theta2_ddot, d1_ddot = sp.symbols("theta2_ddot d1_ddot", real=True)


def test_symbol_names_follow_the_textbook():
    assert symbol_latex("theta2") == r"\theta_{2}"
    assert symbol_latex("theta2_dot") == r"\dot{\theta}_{2}"
    assert symbol_latex("d1_ddot") == r"\ddot{d}_{1}"
    assert symbol_latex("m1") == "m_{1}"
    assert symbol_latex("L3") == "L_{3}"
    assert symbol_latex("Ixx1") == "I_{xx1}"
    assert symbol_latex("Ix3") == "I_{x3}"
    assert symbol_latex("Le") == "L_{e}"
    assert symbol_latex("rho") == r"\rho"
    assert symbol_latex("alpha11") == r"\alpha_{11}"


def test_joint_indices_only_for_names_ending_in_their_index():
    # d1 is joint 1 but prismatic: it still ends in its index; q_a does not.
    assert joint_indices((d1, theta2, sp.Symbol("q_a"))) == {d1: "1", theta2: "2"}


def test_cosines_and_sines_of_joint_sums_use_c_s_notation():
    assert latex(sp.cos(theta2), joints=JOINTS) == "c_{2}"
    assert latex(sp.sin(theta2 + theta3), joints=JOINTS) == "s_{23}"
    assert latex(sp.cos(theta2) ** 2, joints={theta2: "2"}) == "c_{2}^{2}"
    # not a joint sum: plain \cos
    x = sp.Symbol("x")
    assert latex(sp.cos(x)) == r"\cos{\left(x \right)}"
    assert latex(sp.cos(2 * theta2), joints=JOINTS) == r"\cos{\left(2 \theta_{2} \right)}"


def test_products_read_masses_constants_trig_then_rates():
    # Issue 14 and Craig: m_3 L_3 s_2 \ddot{\theta}_2, m_2 l_1 l_2 c_2 (2 \ddot{\theta}_1 + \ddot{\theta}_2)
    assert latex(m3 * (L3 + l3) * theta2_ddot * sp.cos(theta3), joints=JOINTS) == \
        r"m_{3} \left(L_{3} + l_{3}\right) c_{3} \ddot{\theta}_{2}"
    assert latex(-m3 * d1_ddot * sp.sin(theta2) * sp.cos(theta3), joints=JOINTS) == \
        r"- m_{3} s_{2} c_{3} \ddot{d}_{1}"
    theta1_ddot = sp.Symbol("theta1_ddot")
    rates = m3 * L3 * sp.cos(theta2) * (2 * theta1_ddot + theta2_ddot)
    assert latex(rates, joints=JOINTS) == \
        r"m_{3} L_{3} c_{2} \left(2 \ddot{\theta}_{1} + \ddot{\theta}_{2}\right)"
    assert unicode(rates, joints=JOINTS) == "m₃⋅L₃⋅c₂⋅(2⋅θ̈₁ + θ̈₂)"
    assert latex(sp.Rational(3, 10) * sp.Symbol("m") * sp.Symbol("R") ** 2) == \
        r"\frac{3}{10} m R^{2}"
    assert latex(sp.Symbol("h") / 4) == r"\frac{h}{4}"


def test_matrices_print_as_pmatrix_and_display_nodes_in_stored_order():
    R = sp.ImmutableMatrix([[1, 0, 0], [0, -1, 0], [0, 0, -1]])
    omega = sp.ImmutableMatrix([0, 0, theta2_dot])
    z = sp.ImmutableMatrix([0, 0, 1])
    form = plus(times(sp.Transpose(R), omega), times(theta2_dot, z))
    assert latex(form, joints=JOINTS) == (
        r"\begin{pmatrix}1 & 0 & 0\\0 & -1 & 0\\0 & 0 & -1\end{pmatrix}^{T} "
        r"\begin{pmatrix}0\\0\\\dot{\theta}_{2}\end{pmatrix} + \dot{\theta}_{2} "
        r"\begin{pmatrix}0\\0\\1\end{pmatrix}")
    nested = cross(omega, cross(omega, z))
    assert latex(nested) == (r"\begin{pmatrix}0\\0\\\dot{\theta}_{2}\end{pmatrix} \times "
                             r"\left(\begin{pmatrix}0\\0\\\dot{\theta}_{2}\end{pmatrix} \times "
                             r"\begin{pmatrix}0\\0\\1\end{pmatrix}\right)")
    assert latex(times(-1, R)).startswith(r"- \begin{pmatrix}")


def test_numbers_have_six_significant_digits_like_the_seed():
    # Seed, exercise 9: I^1 = diag(7.0686e6, ...) g mm^2
    assert latex(sp.Float(7068583.47057704)) == r"7.06858 \times 10^{6}"
    assert latex(sp.Float(2827.43338823081)) == "2827.43"
    assert latex(sp.Float(0.0)) == "0"


def test_unicode_uses_the_same_names():
    text = unicode(theta2_dot * sp.cos(theta2 + theta3) * sp.Symbol("m1"), joints=JOINTS)
    assert text == "m₁⋅c₂₃⋅θ̇₂"
    assert unicode(sp.Symbol("d1_ddot")) == "d̈₁"
