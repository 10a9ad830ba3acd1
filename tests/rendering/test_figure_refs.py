"""Figures by label: ``figure: {label: ..., caption: ...}`` names an exercise's figure and
``{fig:label}`` in any statement of the set becomes that figure's number, the same number
its caption shows, in every format and language (in the PDF as pdftotext reads it)."""

import re
import shutil
import subprocess

import pytest
from typer.testing import CliRunner

from robodyn.cli.main import app
from robodyn.solvers.errors import ExerciseError
from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve
from robodyn.templates import pdf as pdf_module
from robodyn.templates.rendering import render_document

_CONCEPT = """\
id: q
number: 1
kind: concept
title: Pregunta
statement: {es: "¿Qué es un sólido rígido?", en: "What is a rigid body?"}
answer: {es: "Uno que no se deforma.", en: "One that does not deform."}
"""
_BALL = """\
id: ball
number: 2
kind: body
title: {es: Esfera, en: Sphere}
figure: {label: ball, caption: {es: "La esfera.", en: "The sphere."}}
statement:
  es: "Sea la esfera de la Fig. {fig:ball}, más ligera que el prisma de la Fig. {fig:box}, de radio {R}."
  en: "Consider the sphere of Fig. {fig:ball}, lighter than the prism of Fig. {fig:box}, of radius {R}."
body: {shape: sphere, dimensions: {radius: R}, mass: m}
want: [mass]
"""
_BOX = """\
id: box
number: 3
kind: body
title: {es: Prisma, en: Prism}
figure: {label: box}
statement: {es: "Sea el prisma de la Fig. {fig:box}.", en: "Consider the prism of Fig. {fig:box}."}
body: {shape: cuboid, dimensions: {x: a, y: b, z: c}, mass: m}
want: [mass]
"""


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    path = tmp_path_factory.mktemp("figrefs")
    for name, text in (("a.yaml", _CONCEPT), ("b.yaml", _BALL), ("c.yaml", _BOX)):
        (path / name).write_text(text, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def solutions(folder):
    return [solve(load_exercise(folder / name)) for name in ("a.yaml", "b.yaml", "c.yaml")]


@pytest.mark.parametrize("fmt", ["text", "md", "html"])
@pytest.mark.parametrize("lang,word", [("es", "Figura"), ("en", "Figure")])
def test_references_are_the_numbers_of_the_figures_they_name(solutions, fmt, lang, word, tmp_path):
    # the concept has no figure: the sphere's is figure 1, the prism's figure 2
    out = tmp_path / f"set.{ {'text': 'txt'}.get(fmt, fmt) }"
    text = render_document(solutions, fmt, lang, out=out).read_text(encoding="utf-8")
    assert "Fig. 1, " in text and "Fig. 2, " in text and "Fig. 2." in text
    assert "{fig:" not in text and "{R}" in text          # other placeholders are left alone
    captions = re.findall(rf"{word} (\d)\.", re.sub(r'alt="[^"]*"', "", text))
    assert captions == ["1", "2"]


def test_tex_sets_the_figure_counter_to_the_assembly_number(solutions, tmp_path):
    source = render_document(solutions, "tex", "es", out=tmp_path / "set.tex").read_text(encoding="utf-8")
    assert re.findall(r"\\setcounter\{figure\}\{(\d+)\}", source) == ["0", "1"]
    assert "Fig. 1, m" in source and r"de radio \{R\}" in source


def test_a_robot_caption_names_its_convention():
    from pathlib import Path
    unit = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"
    exercise = load_exercise(unit / "u05-e11.yaml")

    class Unsolved:
        results: dict = {}
    Unsolved.exercise = exercise
    text = render_document([Unsolved()], "text", "en", with_solutions=False)
    flowing = " ".join(text.split())       # the terminal wraps lines at its width
    assert "[Figure 1. Finding the dynamic equations with the EL equations. Denavit-Hartenberg " \
           "frames, modified (Craig) convention.]" in flowing
    assert "the robot shown in Figure 1 using" in flowing


@pytest.mark.skipif(pdf_module.tex_engine() is None or not shutil.which("pdftotext"),
                    reason="no TeX engine or pdftotext installed")
def test_the_pdf_references_match_its_captions(solutions, tmp_path):
    pdf = render_document(solutions, "pdf", "es", out=tmp_path / "set.pdf")
    text = subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout
    text = re.sub(r"\s+", " ", text)
    assert "esfera de la Fig. 1, más ligera que el prisma de la Fig. 2," in text
    assert "Sea el prisma de la Fig. 2." in text
    assert re.findall(r"Figura (\d): ", text) == ["1", "2"]
    assert "Figura 1: La esfera." in text


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_a_reference_to_no_figure_is_a_located_error_when_rendered_or_validated(tmp_path):
    ball = _write(tmp_path, "ball.yaml", _BALL)      # cites {fig:box}, not in this set
    with pytest.raises(ExerciseError) as raised:
        render_document([solve(load_exercise(ball))], "md", "es")
    error = raised.value
    assert (error.file, error.line, error.key) == (str(ball), 7, "statement.es")
    assert "{fig:box} names no figure" in error.message and "ball" in error.hint
    result = CliRunner().invoke(app, ["validate", str(ball)])
    assert result.exit_code == 2 and f"{ball}:7: statement.es" in result.output
    assert "Traceback" not in result.output
    box = _write(tmp_path, "box.yaml", _BOX)
    assert CliRunner().invoke(app, ["validate", str(ball), str(box)]).exit_code == 0


@pytest.mark.parametrize("change,line,key,message", [
    (("label: box", 'label: "a box"'), 5, "figure.label", "is not a figure label"),
    (("figure: {label: box}", "figure: {label: box, size: 3}"), 5, "figure.size", "unknown key"),
    (("Fig. {fig:box}.", "Fig. {fig:}."), 6, "statement.es", "is not a figure reference"),
])
def test_a_malformed_figure_key_is_a_located_error(tmp_path, change, line, key, message):
    path = _write(tmp_path, "box.yaml", _BOX.replace(*change))
    with pytest.raises(ExerciseError) as raised:
        load_exercise(path)
    assert (raised.value.line, raised.value.key) == (line, key) and message in raised.value.message


def test_a_label_twice_in_a_set_and_a_figure_on_a_concept_are_errors(tmp_path):
    first = _write(tmp_path, "one.yaml", _BOX)
    second = _write(tmp_path, "two.yaml", _BOX.replace("id: box", "id: box2"))
    result = CliRunner().invoke(app, ["validate", str(first), str(second)])
    assert result.exit_code == 2
    assert f"{second}:5: figure.label: the figure label 'box' is also used by {first}" in result.output
    concept = _write(tmp_path, "q.yaml", _CONCEPT.replace("kind: concept", "kind: concept\nfigure: {label: q}"))
    with pytest.raises(ExerciseError, match="a concept exercise has no figure"):
        load_exercise(concept)
