"""Line breaking of long formulas (templates/layout.py): width estimates, breaking a long
sum into lines that fit, naming the entries of a wide matrix."""

import sympy as sp

from robodyn.templates.layout import TEXT_WIDTH, EntryNamer, break_form, latex_width
from robodyn.templates.notation import LatexPrinter, joint_indices

theta2, theta3 = sp.symbols("theta2 theta3", real=True)
d1 = sp.Symbol("d1", real=True)
JOINTS = joint_indices((d1, theta2, theta3))


def test_width_estimate_counts_matrix_columns_not_characters():
    assert latex_width("a + b") == 4
    column = r"\begin{pmatrix}0\\0\\1\end{pmatrix}"
    assert latex_width(column) == 3          # one cell wide plus the parentheses
    assert latex_width(r"\dot{\theta}_{2}") < 2


def _long_sum(terms: int):
    symbols = sp.symbols(f"a1:{terms + 1}")
    return sum(s * sp.cos(theta2) * sp.Symbol("m3") * sp.Symbol("L3") for s in symbols)


def test_long_scalar_sum_breaks_into_quad_plus_lines_that_fit():
    broken = break_form(_long_sum(30), LatexPrinter({"joint_indices": JOINTS}), EntryNamer(), 50)
    assert len(broken.lines) > 2
    assert all(latex_width(line) <= 50 for line in broken.lines)
    assert all(line.startswith(("+ ", "- ")) for line in broken.lines[1:])


def test_wide_matrix_becomes_named_entries_like_the_seed_alphas():
    wide = sp.ImmutableMatrix([[_long_sum(12), 0], [0, _long_sum(2)]])
    broken = break_form(wide, LatexPrinter(), EntryNamer(), TEXT_WIDTH)
    assert broken.lines == [r"\begin{pmatrix}\alpha_{11} & 0\\0 & \alpha_{22}\end{pmatrix}"]
    names = [name for name, _ in broken.definitions]
    assert names == [r"\alpha_{11}", r"\alpha_{22}"]
    assert all(latex_width(line) <= TEXT_WIDTH for _, lines in broken.definitions
               for line in lines)


def test_entry_names_skip_letters_the_exercise_uses():
    namer = EntryNamer(taken={"alpha"})
    assert namer.next() == "beta"


def test_width_counts_fractions_by_their_wider_part_and_scripts_smaller():
    assert latex_width("a + b + c") == 7.0                    # letters 1, operators 2
    assert latex_width(r"\frac{a + b + c}{d}") == 7.4         # the wider part, plus the bar
    assert latex_width("x^{2}") == 1.7                         # scripts at 70 %


def test_a_short_form_is_one_line_without_definitions():
    broken = break_form(sp.Symbol("m") * sp.cos(theta2), LatexPrinter({"joint_indices": JOINTS}),
                        EntryNamer(), TEXT_WIDTH)
    assert broken.lines == ["m c_{2}"] and broken.definitions == []
