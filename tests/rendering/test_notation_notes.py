"""Documents explain c_i, s_ij and the dots once, where first used; entries of G are G_i."""

from pathlib import Path

import pytest

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve
from robodyn.templates.rendering import render_solution

EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
NOTES = {"es": ("Aquí $c_{i} = \\cos \\theta_{i}$", "Un punto sobre una magnitud"),
         "en": ("Here $c_{i} = \\cos \\theta_{i}$", "A dot over a quantity")}


@pytest.fixture(scope="module")
def prr():
    return solve(load_exercise(EXERCISES / "u05-e10.yaml"))


@pytest.mark.parametrize("lang", ["es", "en"])
@pytest.mark.parametrize("fmt", ["md", "tex"])
def test_abbreviations_are_explained_once_after_their_first_use(prr, fmt, lang):
    doc = render_solution(prr, fmt, lang)
    trig, dots = NOTES[lang]
    assert doc.count(trig) == 1 and doc.count(dots) == 1
    # right after the equation that first uses c_2, before any other equation
    after = doc[doc.index("c_{2}"):doc.index(trig)]
    assert "&=" not in after


@pytest.mark.parametrize("lang", ["es", "en"])
def test_the_terminal_and_html_explain_them_too(prr, lang):
    text = render_solution(prr, "text", lang)
    assert "cᵢ = cos θᵢ" in text and "= dx/dt" in text
    html = render_solution(prr, "html", lang)
    assert html.count("θ") and ("Aquí" in html if lang == "es" else "Here" in html)


def test_no_result_entry_borrows_a_dh_letter(prr):
    tex = render_solution(prr, "tex", "en")
    assert r"\alpha_{1} &=" not in tex and r"\alpha_{11} &=" not in tex
    assert r"\tau_{1}\\\tau_{2}\\\tau_{3}" in tex
