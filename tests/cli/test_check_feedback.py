"""`robodyn check --feedback DIR --feedback-format ... --class-report FILE.html` end to end."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from robodyn.cli.check_command import register
from support.cli_apps import app_with
from robodyn.templates import pdf as pdf_module

ROOT = Path(__file__).resolve().parents[2]
EXERCISES = ROOT / "exercises" / "unidad05"
DATA = Path(__file__).resolve().parents[1] / "data" / "answers"

app = app_with(register)
runner = CliRunner()


@pytest.fixture(scope="module")
def key_dir(unit_key_folder):
    return unit_key_folder


@pytest.fixture()
def two_students(tmp_path):
    folder = tmp_path / "answers"
    folder.mkdir()
    shutil.copy(DATA / "class" / "S01.yaml", folder / "S01.yaml")
    (folder / "hostile.yaml").write_text(
        'student: {id: "<script>", name: "<script>alert(1)</script>"}\n'
        "answers:\n  u05-e10:\n    tau.1: '\\input{/etc/passwd}'\n    M.1.1: 'm2 + m3'\n", encoding="utf-8")
    return folder


def run(*args):
    return runner.invoke(app, ["check", *map(str, args)])


def test_markdown_and_html_feedback_and_a_class_report(key_dir, two_students, tmp_path):
    feedback, report = tmp_path / "feedback", tmp_path / "class.html"
    result = run(two_students, "--key", key_dir, "--feedback", feedback, "--feedback-format", "md,html",
                 "--class-report", report, "--lang", "en", "--jobs", "1")
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in feedback.iterdir()) == ["S01.html", "S01.md", "_script_.html", "_script_.md"]
    page = (feedback / "_script_.html").read_text(encoding="utf-8")
    assert "<script>" not in page and "&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert "\\input{/etc/passwd}" in page and "invalid" in page and "the term <math" in page
    summary = report.read_text(encoding="utf-8")
    assert "<script>" not in summary and summary.count('<img src="data:image/png;base64,') >= 5
    assert "1 of 2 dropped" in summary      # M.1.1: the hostile student dropped m1


def test_the_default_is_markdown_and_other_documents_in_the_folder_are_refused(key_dir, two_students, tmp_path):
    feedback = tmp_path / "feedback"
    assert run(two_students, "--key", key_dir, "--feedback", feedback, "--feedback-format", "html").exit_code == 0
    result = run(two_students, "--key", key_dir, "--feedback", feedback)
    assert result.exit_code == 2 and ".html" in result.output and "no feedback document" in result.output
    assert sorted(p.suffix for p in feedback.iterdir()) == [".html", ".html"]    # untouched
    result = run(two_students, "--key", key_dir, "--feedback", feedback, "--feedback-format", "docx")
    assert result.exit_code == 2 and "docx" in result.output


def test_the_class_report_never_overwrites_an_input(key_dir, two_students):
    result = run(two_students, "--key", key_dir, "--class-report", two_students / "S01.yaml")
    assert result.exit_code == 2 and "refusing" in result.output
    assert "Lucía" in (two_students / "S01.yaml").read_text(encoding="utf-8")


@pytest.mark.skipif(pdf_module.tex_engine() is None, reason="no TeX engine installed")
def test_pdf_feedback_one_document_per_student(key_dir, two_students, tmp_path):
    feedback = tmp_path / "feedback"
    result = run(two_students, "--key", key_dir, "--feedback", feedback, "--feedback-format", "pdf",
                 "--feedback-format", "md", "--reveal")
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in feedback.iterdir()) == ["S01.md", "S01.pdf", "_script_.md", "_script_.pdf"]
    assert all((feedback / name).read_bytes().startswith(b"%PDF") for name in ("S01.pdf", "_script_.pdf"))
