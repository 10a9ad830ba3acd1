"""`robodyn sheets`: a sheet per student with their numbers (read back with pdftotext), the
key, variants.json; nothing written outside the folder; unsafe ids refused."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robodyn.cli.main import app

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = [str(ROOT / "exercises" / "variants" / "u05-e09-variants.yaml"),
             str(ROOT / "exercises" / "variants" / "u05-e10-variants.yaml")]
runner = CliRunner()
SHEET_BYTES = 200_000       # robodyn splits these 2-page sheets to ~180 KB; poppler's pdfunite, ~218 KB
needs_tex = pytest.mark.skipif(not (shutil.which("pdflatex") and shutil.which("pdftotext")),
                               reason="needs pdflatex and poppler's pdftotext")


def roster(folder: Path, text: str) -> Path:
    path = folder / "class.csv"
    path.write_text(text, encoding="utf-8")
    return path


def pdf_text(path: Path) -> str:
    return subprocess.run(["pdftotext", "-layout", str(path), "-"], check=True, capture_output=True,
                          text=True).stdout


@needs_tex
def test_each_pdf_sheet_carries_its_students_numbers_and_the_key_every_students(tmp_path):
    inputs = tmp_path / "in"
    inputs.mkdir()
    path = roster(inputs, "student_id,name\nA1,Lucía Fernández\nB2,Tomás Köhler\n")
    out = tmp_path / "out"
    result = runner.invoke(app, ["sheets", *EXERCISES, "--roster", str(path), "--seed", "t1", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == ["A1.pdf", "B2.pdf", "key.pdf", "variants.json"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in", "out"]          # nothing else written
    assert sorted(p.name for p in inputs.iterdir()) == ["class.csv"]
    table = json.loads((out / "variants.json").read_text(encoding="utf-8"))
    names = {"A1": "Lucía Fernández", "B2": "Tomás Köhler"}
    for student, other in (("A1", "B2"), ("B2", "A1")):
        text = pdf_text(out / f"{student}.pdf")
        assert f"{names[student]} ({student})" in text and names[other] not in text
        cone = table[student]["u05-e09v"]
        assert f"radio {cone['R']} y altura {cone['h']}" in text
        assert f"R = {cone['R']}, h = {cone['h']}" in text             # the data line
        assert f"m3 = {table[student]['u05-e10v']['m3']}" in text.replace("m₃", "m3").replace("m 3", "m3")
        assert "Solución" not in text                                   # no solutions on a sheet
        # split by robodyn: each object once (poppler's pdfunite gave every page its fonts)
        assert (out / f"{student}.pdf").stat().st_size < SHEET_BYTES
    key = pdf_text(out / "key.pdf")
    assert "Solución" in key                                            # the worked solutions, once
    first, second = key.index("Lucía Fernández (A1)"), key.index("Tomás Köhler (B2)")
    for student, section in (("A1", key[first:second]), ("B2", key[second:])):
        cone = table[student]["u05-e09v"]
        assert f"R = {cone['R']}, h = {cone['h']}" in section           # each section at its numbers
        assert "Valores numéricos" in section


def test_html_sheets_and_the_table_key(tmp_path):
    path = roster(tmp_path, "student_id,name\nA1,Ana\nB2,Eva <b>\n")
    out = tmp_path / "out"
    result = runner.invoke(app, ["sheets", EXERCISES[0], "--roster", str(path), "--seed", "t2", "-o", str(out),
                                 "--format", "html", "--key-format", "table", "--lang", "en"])
    assert result.exit_code == 0, result.output
    table = json.loads((out / "variants.json").read_text(encoding="utf-8"))
    page = (out / "B2.html").read_text(encoding="utf-8")
    assert "Eva &lt;b&gt; (B2)" in page and "<b>" not in page.replace("<body>", "")
    assert f"<mn>{table['B2']['u05-e09v']['R'].split()[0]}</mn>" in page
    key = (out / "key.html").read_text(encoding="utf-8")
    assert key.count("<td>u05-e09v</td>") >= 2 and "Numeric answers" in key


@pytest.mark.parametrize("student_id", ["../evil", "key", "a/b"])
def test_an_unsafe_student_id_is_refused_with_its_line(tmp_path, student_id):
    path = roster(tmp_path, f"student_id,name\nA1,Ana\n{student_id},Eve\n")
    out = tmp_path / "out"
    result = runner.invoke(app, ["sheets", EXERCISES[0], "--roster", str(path), "--seed", "s", "-o", str(out)])
    assert result.exit_code == 2
    assert f"class.csv:3: student_id {student_id!r} is not a safe file name" in result.stderr
    assert not out.exists()
