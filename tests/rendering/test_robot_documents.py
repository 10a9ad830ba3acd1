"""The seed's robot exercises rendered from their files: the DH table and the dynamic model."""

from pathlib import Path

import pytest

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve
from robodyn.templates.rendering import render_solution

UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


@pytest.fixture(scope="module")
def prr():
    return solve(load_exercise(UNIT / "u05-e10.yaml"))


def test_dh_table_is_a_table_in_markdown_and_on_the_terminal(prr):
    md = render_solution(prr, "md", "es")
    assert r"\begin{array}{c|cccc} i & \alpha_{i-1} & a_{i-1} & d_i & \theta_i \\ \hline" in md
    assert r"1 & 0 & L_{1} & d_{1} & 0" in md
    assert r"2 & -90^{\circ} & 0 & L_{2} & \theta_{2}" in md   # degrees, as the file and the seed write them
    text = render_solution(prr, "text", "es")
    rows = [line.split() for line in text.splitlines() if line.startswith(("1 ", "2 ", "3 ", "e "))]
    assert ["1", "0", "L₁", "d₁", "0"] in rows and ["e", "0", "0", "Lₑ", "0"] in rows
    assert ["2", "-90°", "0", "L₂", "θ₂"] in rows


def test_solution_reads_like_the_source_in_both_languages(prr):
    es = render_solution(prr, "md", "es")
    en = render_solution(prr, "md", "en")
    assert "Solución 10" in es and "Iteraciones externas" in es and "antisimetría" in es
    assert "Solution 10" in en and "Outward iterations" in en
    # tau_1 with the m_1 the source drops, in the seed's notation
    assert r"\left(m_{1} + m_{2} + m_{3}\right) \ddot{d}_{1}" in es
