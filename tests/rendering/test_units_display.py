"""Every numeric result carries its unit, in every format and both languages."""

from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve
from robodyn.templates.notation import latex, unicode
from robodyn.templates.rendering import render_solution
from robodyn.templates.units_text import unit_latex, unit_unicode, with_units

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


@pytest.fixture(scope="module")
def cone():
    return solve(load_exercise(EXERCISES / "u05-e09.yaml"))


@pytest.mark.parametrize("lang", ["es", "en"])
def test_the_cone_numbers_have_their_units_in_every_format(cone, lang):
    text = render_solution(cone, "text", lang)
    assert "m = 2827.43 g" in text and "R = 100 mm, h = 100 mm, ρ = 2700 kg/m³" in text
    assert "⎥ g·mm²" in text and "⎥ mm" in text
    for fmt in ("md", "tex"):
        doc = render_solution(cone, fmt, lang)
        assert r"m &= 2827.43\;\text{g}" in doc
        assert r"\end{pmatrix}\;\text{g}\,\text{mm}^{2}" in doc
        assert r"\rho = 2700\;\text{kg}/\text{m}^{3}" in doc
    html = render_solution(cone, "html", lang)
    assert "<mtext>g</mtext>" in html and "<mtext>mm</mtext>" in html


def test_units_print_upright_and_entries_can_carry_their_own():
    assert unit_latex("g*mm^2") == r"\text{g}\,\text{mm}^{2}" and unit_latex("1") == ""
    assert unit_unicode("kg/m^3") == "kg/m³"
    tau = with_units(sp.ImmutableMatrix([sp.Float(1.5), sp.Float(0.25), 0]), ["N*m", "N", "N"])
    assert latex(tau) == (r"\begin{pmatrix}1.5\;\text{N}\,\text{m}\\0.25\;\text{N}\\0"
                          r"\end{pmatrix}")
    assert "1.5 N·m" in unicode(tau) and "0.25 N" in unicode(tau)
