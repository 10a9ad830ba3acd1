"""A student's numbers in the statement: {R} outside math only, and the data line under it."""

from __future__ import annotations

from pathlib import Path

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solution_cache import cached_solve
from robodyn.solvers.variants.apply import apply_variant
from robodyn.solvers.variants.quantities import read_choice
from robodyn.solvers.variants.solution import variant_solution
from robodyn.templates.rendering import render_document
from robodyn.templates.statement_values import fill_placeholders, statement_with_values

ROOT = Path(__file__).resolve().parents[2]
CONE = load_exercise(ROOT / "exercises" / "variants" / "u05-e09-variants.yaml")
DRAWN = {"R": read_choice("95 mm"), "h": read_choice("120 mm"), "rho": read_choice("7850 kg/m^3")}


def test_only_varied_names_outside_math_are_replaced():
    text = r"radio {R}, $I_{R}$, \{1\}, {fig:cone}, {other} y {h}"
    assert fill_placeholders(text, {"R": "95 mm", "h": "1 m"}) == \
        r"radio 95 mm, $I_{R}$, \{1\}, {fig:cone}, {other} y 1 m"


def test_the_data_line_lists_every_varied_parameter_in_each_language():
    spec = apply_variant(CONE, DRAWN).variants
    es = statement_with_values("Sea el cono de radio {R}.", spec, "es")
    assert es.splitlines()[-1] == (r"Datos: $R = 95\;\text{mm}$, $h = 120\;\text{mm}$, "
                                   r"$\rho = 7850\;\text{kg}/\text{m}^{3}$.")
    assert es.startswith(r"Sea el cono de radio $95\;\text{mm}$.")
    assert statement_with_values("x", spec, "en").splitlines()[-1].startswith("Data: $R = 95")


def test_a_students_sheet_in_every_format_carries_their_numbers():
    solution = variant_solution(cached_solve(CONE), apply_variant(CONE, DRAWN))
    text = render_document([solution], "text", "es", with_solutions=False)
    assert "de radio 95 mm y altura 120 mm" in text
    assert "Datos: R = 95 mm, h = 120 mm, ρ = 7850 kg/m³." in text
    html = render_document([solution], "html", "en", with_solutions=False)
    assert "<mn>95</mn>" in html and "Data:" in html
    tex = render_document([solution], "tex", "es", with_solutions=False)
    assert r"Datos: $R = 95\;\text{mm}$" in tex


def test_a_plain_render_keeps_the_statement_symbolic():
    text = render_document([cached_solve(CONE)], "md", "en", with_solutions=False)
    assert "of radius $R$, height $h$ and density $\\rho$" in text
    assert "Data:" not in text
