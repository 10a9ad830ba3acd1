"""The report generator: golden md/tex for a body and a robot exercise, escaping, the CLI."""

import os
import re
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from support.render_fixtures import concept_solution, prism_solution, prr_solution
from robodyn.cli.render_command import register
from support.cli_apps import app_with
from robodyn.solvers.errors import OutputError
from robodyn.templates.rendering import render_document, render_solution, write_atomic

GOLDEN = Path(__file__).resolve().parents[1] / "golden"
EXERCISES = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
HOSTILE = r"\input{/etc/passwd} 100% & #1 <script>alert(1)</script>"


def _golden(name: str, text: str) -> None:
    path = GOLDEN / name
    if os.environ.get("ROBODYN_UPDATE_GOLDEN") == "1":
        path.write_text(text, encoding="utf-8")
    assert path.exists(), f"no golden file {name}; create it with ROBODYN_UPDATE_GOLDEN=1"
    assert text == path.read_text(encoding="utf-8"), (
        f"{name} changed; review and regenerate with ROBODYN_UPDATE_GOLDEN=1")


@pytest.mark.parametrize("fmt", ["md", "tex"])
def test_prism_steiner_matches_golden(fmt):
    _golden(f"prism_e08.{fmt}", render_solution(prism_solution(), fmt, "es"))


@pytest.mark.parametrize("fmt", ["md", "tex"])
def test_prr_newton_euler_matches_golden(fmt):
    _golden(f"prr_e10.{fmt}", render_solution(prr_solution(), fmt, "es"))


def test_prism_result_reads_like_seed_solution_8():
    tex = render_solution(prism_solution(), "tex", "es")
    # Seed: I^1 entries (1/3) m (a^2 + c^2) and -(1/4) m a b
    assert r"\frac{1}{3} m \left(a^{2} + c^{2}\right)" in tex
    assert r"- \frac{1}{4} m a b" in tex
    assert r"\mathbf{I}^{1} &= R_C^{1}" in tex
    assert "Solución 8" in tex and "Ejercicio 8" in tex


def test_robot_chain_uses_c_s_and_dots():
    tex = render_solution(prr_solution(), "tex", "es")
    assert r"c_{2} & - s_{2} & 0 & 0" in tex
    assert r"c_{23} \dot{\theta}_{2}^{2}" in tex
    assert r"\cos{\left(" not in tex   # (\cos appears only where c_i is explained)


def test_english_headings():
    text = render_solution(prism_solution(), "md", "en")
    assert text.startswith("## Exercise 8. Inertia tensor of a prism")
    assert "### Solution 8" in text


def test_text_format_is_unicode_math():
    text = render_solution(prr_solution(), "text", "es")
    assert "θ̇₂" in text and "c₂₃" in text
    assert "\\" not in text


def test_concept_answer_is_shown_in_italics():
    md = render_solution(concept_solution("El tensor de inercia"), "md", "es")
    assert "*Es una matriz que caracteriza la inercia rotacional.*" in md


def test_hostile_title_stays_text_in_tex():
    tex = render_document([concept_solution(HOSTILE)], "tex", title=HOSTILE)
    assert r"\input{" not in tex
    assert r"\textbackslash{}input\{/etc/passwd\} 100\% \& \#1" in tex
    assert "<script>" in tex          # harmless in LaTeX, printed as text


def test_math_in_statements_stays_math_but_commands_are_whitelisted():
    solution = concept_solution("t", statement=r"Sea $\theta_2$ y $\input{/etc/passwd}$ 5%")
    tex = render_solution(solution, "tex")
    assert r"$\theta_2$" in tex
    assert r"$\backslash\mathrm{input}\{/etc/passwd\}$ 5\%" in tex


def test_hostile_title_is_escaped_in_markdown_and_html():
    md = render_document([concept_solution(HOSTILE)], "md", title=HOSTILE)
    assert "<script>" not in md
    html = render_document([concept_solution(HOSTILE)], "html", title=HOSTILE)
    assert "<script>" not in html and "&lt;script&gt;alert(1)&lt;/script&gt;" in html


def test_problem_sheet_has_no_solutions():
    md = render_document([prism_solution(), prr_solution()], "md", with_solutions=False)
    assert "Ejercicio 8" in md and "Ejercicio 10" in md
    assert "Solución" not in md and "aligned" not in md


def test_write_atomic_refuses_inputs(tmp_path):
    source = tmp_path / "e.yaml"
    source.write_text("id: x\n")
    with pytest.raises(OutputError, match="refusing"):
        write_atomic(source, "boom", protect=[source])
    assert source.read_text() == "id: x\n"


# -- the command ------------------------------------------------------------------------
def _app() -> typer.Typer:
    return app_with(register)


def _copy_exercises(folder: Path, names) -> None:
    for name in names:
        (folder / name).write_text((EXERCISES / name).read_text(encoding="utf-8"),
                                   encoding="utf-8")


def test_render_folder_to_markdown_orders_by_number_and_skips_answer_files(tmp_path):
    _copy_exercises(tmp_path, ["u05-e02.yaml", "u05-e01.yaml"])
    (tmp_path / "source-answers.yaml").write_text(
        "student: {id: A1, name: Ana}\nanswers: {}\n", encoding="utf-8")
    result = CliRunner().invoke(_app(), ["render", str(tmp_path), "--format", "md"])
    assert result.exit_code == 0, result.output
    headings = re.findall(r"^## (Ejercicio \d+)", result.stdout, re.M)
    assert headings == ["Ejercicio 1", "Ejercicio 2"]


def test_render_tex_to_a_new_folder_writes_tex(tmp_path):
    _copy_exercises(tmp_path, ["u05-e01.yaml"])
    out = tmp_path / "build" / "set.tex"
    result = CliRunner().invoke(_app(), ["render", str(tmp_path / "u05-e01.yaml"),
                                         "--format", "tex", "-o", str(out), "--lang", "en"])
    assert result.exit_code == 0, result.output
    text = out.read_text(encoding="utf-8")
    assert r"\begin{document}" in text and r"\tableofcontents" in text
    assert "[english]{babel}" in text


def test_render_refuses_to_overwrite_an_input(tmp_path):
    _copy_exercises(tmp_path, ["u05-e01.yaml"])
    target = tmp_path / "u05-e01.yaml"
    before = target.read_text(encoding="utf-8")
    result = CliRunner().invoke(_app(), ["render", str(target), "-o", str(target)])
    assert result.exit_code == 2
    assert "refusing to overwrite" in result.stderr
    assert target.read_text(encoding="utf-8") == before


def test_render_unknown_format_is_a_usage_error(tmp_path):
    _copy_exercises(tmp_path, ["u05-e01.yaml"])
    result = CliRunner().invoke(_app(), ["render", str(tmp_path), "--format", "docx"])
    assert result.exit_code == 2 and "unknown format" in result.stderr


UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


@pytest.mark.parametrize("lang", ["es", "en"])
@pytest.mark.parametrize("fmt", ["md", "tex"])
@pytest.mark.parametrize("exercise", ["u05-e08", "u05-e10"])
def test_unit05_exercise_from_its_file_matches_golden(exercise, fmt, lang):
    # the whole chain, file -> loader -> solver -> renderer, for one body and one robot
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.solve import solve
    solution = solve(load_exercise(UNIT / f"{exercise}.yaml"))
    _golden(f"{exercise}.{lang}.{fmt}", render_solution(solution, fmt, lang))
