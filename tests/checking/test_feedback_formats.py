"""Feedback a student can use: HTML and PDF documents, the step where the work departs,
follow-through wording, the class report, entries named M₁,₁ on the terminal."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest
import sympy as sp

from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.results import CheckReport, ItemResult, StudentResult
from robodyn.templates import pdf as pdf_module
from robodyn.templates.check_report import report_table, report_to_data, write_feedback
from robodyn.templates.class_report import class_report_html
from robodyn.solvers.checking.class_summary import summarise
from robodyn.templates.feedback import feedback_html, feedback_markdown, feedback_tex

needs_tex = pytest.mark.skipif(pdf_module.tex_engine() is None or not shutil.which("pdftotext"),
                               reason="no TeX engine or pdftotext installed")
HOSTILE_ANSWER = r"\input{/etc/passwd} $\write18{rm}$ <b>"


def _student(keys, name="<script>alert(1)</script>", id_="A1", answer=HOSTILE_ANSWER):
    prr, cone = keys["u05-e10"], keys["u05-e09"]
    m1, d1dd, h = prr.symbols["m1"], prr.symbols["d1_ddot"], cone.symbols["h"]
    items = (
        ItemResult("u05-e09", "center_of_mass.3", "h/3", "incorrect", 0, 1,
                   (Diagnosis("term_factor", terms=(h / 4,), data={"factor": sp.Rational(4, 3)}),),
                   parsed=h / 3, departs="center_of_mass.3"),
        ItemResult("u05-e09", "inertia_com", "[[a]]", "follow_through", 1, 1,
                   consistent_with=(("center_of_mass.3", "h/3"),), departs="center_of_mass.3"),
        ItemResult("u05-e10", "tau.1", answer, "incorrect", 0, 1,
                   (Diagnosis("missing_term", terms=(m1 * d1dd,)),), joints=prr.q, departs="tau.1"),
        ItemResult("u05-e10", "M", "[[m2+m3,0,0],[0,0,0],[0,0,0]]", "partial", 0.8889, 1,
                   (Diagnosis("missing_term", terms=(m1,), entry=(1, 1), data={"result": "M"}),),
                   joints=prr.q, departs="M.1.1"),
    )
    return StudentResult(id_, name, "answers/a.yaml", items)


def test_html_shows_the_answer_as_written_the_verdict_the_mistake_and_the_departure(unit_keys):
    page = feedback_html(_student(unit_keys), "en", keys=unit_keys)
    assert "<script>" not in page and "&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert "<b>" not in page
    # the answer as written, verbatim and inert, and the verdict and points
    assert r"\input{/etc/passwd} $\write18{rm}$ &lt;b&gt;" in page
    assert re.search(r'<span class="verdict incorrect">incorrect</span> <span class="points">0 / 1', page)
    assert "the term <math" in page and "is missing" in page
    # the step of the worked solution where tau_1 departs: its section and sentence
    assert "Where your work first departs from the worked solution" in page
    assert "Inward iterations" in page and "so the force of prismatic joint" in page
    assert page.count("<math") > 10 and "https://" not in page and 'src="http' not in page   # self-contained


def test_reveal_shows_the_key_value_at_the_step(unit_keys):
    student = _student(unit_keys)
    hidden = feedback_markdown(student, "en", keys=unit_keys)
    shown = feedback_markdown(student, "en", keys=unit_keys, reveal=True)
    assert "The worked solution has" not in hidden and "The worked solution has: $$z_C = \\frac{h}{4}$$" in shown
    assert "$$z_C = \\frac{1}{m} \\int_V z \\, dm$$" in hidden        # the step is named either way
    assert "The worked solution has" in feedback_html(student, "en", keys=unit_keys, reveal=True)
    assert "The worked solution has" not in feedback_html(student, "en", keys=unit_keys)


def test_follow_through_is_worded_in_both_languages_with_the_earlier_answer_in_notation(unit_keys):
    student = _student(unit_keys)
    assert "- consistent with your $z_C = \\frac{h}{3}$" in feedback_markdown(student, "en", keys=unit_keys)
    assert "- coherente con tu $z_C = \\frac{h}{3}$" in feedback_markdown(student, "es", keys=unit_keys)
    assert "### `inertia_com` — arrastre (1 / 1)" in feedback_markdown(student, "es", keys=unit_keys)
    data = report_to_data(CheckReport((student,), ()), "en")
    item = data["students"][0]["items"][1]
    assert item["consistent_with"] == [{"item": "center_of_mass.3", "answer": "h/3"}]
    assert item["departs"] == "center_of_mass.3" and item["feedback"] == "consistent with your z_C = h/3"
    assert data["students"][0]["items"][0]["consistent_with"] == []


def test_the_terminal_table_names_entries_with_unicode_subscripts(unit_keys):
    from rich.console import Console
    console = Console(width=220, record=True)
    console.print(report_table(CheckReport((_student(unit_keys),), ()), "en"))
    text = console.export_text()
    assert "M₁,₁: the term m₁ is missing" in text and "M_{1,1}" not in text
    assert "follow-through" in text and "consistent with your z_C = h/3" in text


def _pdf_text(path) -> str:
    return subprocess.run(["pdftotext", str(path), "-"], capture_output=True, text=True, check=True).stdout


@needs_tex
def test_the_pdf_prints_hostile_text_and_names_the_step(unit_keys, tmp_path):
    report = CheckReport((_student(unit_keys, name="Ana <script> \\input{x} 雷 τ₁"),
                          _student(unit_keys, name="Beto", id_="B2")), ())
    written = write_feedback(tmp_path / "fb", report, "en", formats=("pdf", "md"), keys=unit_keys)
    assert sorted(p.name for p in written) == ["A1.md", "A1.pdf", "B2.md", "B2.pdf"]
    text = _pdf_text(tmp_path / "fb" / "A1.pdf")
    assert re.search(r"Ana <script> \\input\{x\} \? τ\s*1", text)
    assert "\\input{/etc/passwd}" in text and "incorrect" in text
    assert "Where your work first departs" in text and "Inward iterations" in text
    assert not list(tmp_path.glob("**/*.tex"))


def test_the_latex_source_keeps_student_text_out_of_tex(unit_keys):
    source = feedback_tex(_student(unit_keys), "en", keys=unit_keys)
    assert "\\input{" not in source and "\\write18" not in source
    assert "\\textbackslash{}input\\{/" in source and "\\textbackslash{}write18" in source


def test_the_class_report_counts_a_planted_mistake_and_draws_each_item(unit_keys):
    prr = unit_keys["u05-e10"]
    m1, d1dd = prr.symbols["m1"], prr.symbols["d1_ddot"]
    dropped = ItemResult("u05-e10", "tau.1", "x", "incorrect", 0, 1,
                         (Diagnosis("missing_term", terms=(m1 * d1dd,)),), joints=prr.q)
    right = ItemResult("u05-e10", "tau.1", "y", "correct", 1, 1)
    other = ItemResult("u05-e10", "G.2", "<img src=x onerror=alert(1)>", "invalid", 0, 1,
                       (Diagnosis("parse_error", data={"message": "<b>", "position": 1, "excerpt": "<img"}),))
    report = CheckReport((StudentResult("A", "", "", (dropped, other)), StudentResult("B", "", "", (dropped,)),
                          StudentResult("C", "", "", (right,))), ())
    summary = summarise(report)
    assert [(i.item, i.total, i.verdicts["incorrect"]) for i in summary.items] == [("tau.1", 3, 2), ("G.2", 1, 0)]
    page = class_report_html(summary, "en")
    text = re.sub(r"<[^>]+>", "", page)
    assert re.search(r"2 of 3 dropped\s*m\s*1\s*d\W*1\s*in\s*τ\s*1", text)
    assert "1 of 1 wrote" in text and "<b>" not in page and "<img src=x" not in page
    assert page.count('<img src="data:image/png;base64,') == len(summary.items) == 2
    es = re.sub(r"<[^>]+>", "", class_report_html(summary, "es"))
    assert re.search(r"2 de 3 omitieron\s*m", es)
