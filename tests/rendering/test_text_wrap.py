"""Terminal text fits the terminal (its width, 100 columns when not a terminal), breaking
long formulas at their top-level + and −, and says each thing once."""

import unicodedata
from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solution_cache import cached_solve
from robodyn.templates.layout import EntryNamer
from robodyn.templates.notation import UnicodePrinter
from robodyn.templates.rendering import render_solution
from robodyn.templates.text_wrap import FormBreaker, rendered, text_columns, wrap_linear

EXERCISES = Path(__file__).resolve().parents[2] / "exercises"


def width(line: str) -> int:
    return sum(0 if unicodedata.combining(ch) else 1 for ch in line)


@pytest.fixture(scope="module")
def prr():
    return cached_solve(load_exercise(EXERCISES / "unidad05" / "u05-e10.yaml"))


@pytest.fixture(scope="module")
def puma():
    return cached_solve(load_exercise(EXERCISES / "robots" / "puma560.yaml"))


def test_not_a_terminal_means_100_columns(monkeypatch):
    monkeypatch.delenv("COLUMNS", raising=False)
    assert text_columns() == 100       # pytest captures stdout: not a terminal
    monkeypatch.setenv("COLUMNS", "72")
    assert text_columns() == 72


@pytest.mark.parametrize("columns, lang", [(100, "es"), (100, "en"), (60, "es")])
def test_no_line_of_exercise_10_is_over_the_limit(prr, monkeypatch, columns, lang):
    monkeypatch.setenv("COLUMNS", str(columns))
    text = render_solution(prr, "text", lang)
    lines = text.split("\n")
    assert max(width(line) for line in lines) <= columns
    assert len(lines) > 300       # the whole solution is there, not cut


def test_no_line_of_the_puma_560_is_over_the_limit(puma, monkeypatch):
    monkeypatch.delenv("COLUMNS", raising=False)
    text = render_solution(puma, "text", "en")
    assert max(width(line) for line in text.split("\n")) <= 100
    assert "M₁₁ = " in text


@pytest.mark.parametrize("lang, word", [("es", "antisim"), ("en", "skew-sym")])
def test_exercise_10_says_the_skew_symmetry_once(prr, lang, word):
    text = render_solution(prr, "text", lang)
    assert text.lower().count(word) == 1


def test_the_skew_symmetry_sentence_is_once_in_the_documents_too(prr):
    for fmt in ("md", "tex"):
        assert render_solution(prr, fmt, "en").count("skew-symmetr") == 1, fmt


def test_a_wide_matrix_is_shown_by_its_entries_each_defined_once(prr, monkeypatch):
    monkeypatch.delenv("COLUMNS", raising=False)
    text = render_solution(prr, "text", "es")
    definitions = [line.split(" = ")[0] for line in text.split("\n")
                   if " = " in line and line[:1] in "αβγδηκλμνξσχψζ"]
    assert definitions and len(definitions) == len(set(definitions))
    assert "donde:" in text


def test_a_long_sum_breaks_between_whole_terms():
    x = sp.symbols("x1:30")
    total = sum((-1) ** k * (k + 1) * s for k, s in enumerate(x))
    breaker = FormBreaker(UnicodePrinter(), EntryNamer(), 40)
    lines = ["\n".join(rendered(piece)[0]) for piece in breaker.lines(total)]
    assert len(lines) > 3 and all(width(line) <= 40 for line in lines)
    assert lines[0].startswith("x₁") and all(line[:2] in ("+ ", "- ") for line in lines[1:])
    assert sum(line.count("x") for line in lines) == 29


def test_a_linear_line_breaks_at_its_outermost_sign():
    text = "t₁ = a + b⋅(c + d - e) + f⋅(g - h) - k"
    assert wrap_linear(text, 24, "     ") == ["t₁ = a + b⋅(c + d - e)", "     + f⋅(g - h) - k"]
    assert wrap_linear("short", 24) == ["short"]


def test_the_terminal_does_not_depend_on_the_pages_line_breaking(monkeypatch, prr):
    """The terminal skips breaking LaTeX into page rows (it shows the forms themselves); its
    text, abbreviation notes included, is what it would be with the rows broken."""
    import robodyn.templates.rendering as rendering
    monkeypatch.setenv("COLUMNS", "72")
    quick = render_solution(prr, "text", "es")
    original = rendering.solution_blocks
    monkeypatch.setattr(rendering, "solution_blocks",
                        lambda solution, lang, broken=True: original(solution, lang, broken=True))
    assert render_solution(prr, "text", "es") == quick
    assert "Aquí cᵢ = cos θᵢ y sᵢ = sin θᵢ" in quick   # the c/s abbreviation note is still there
