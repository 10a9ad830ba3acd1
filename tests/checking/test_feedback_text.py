"""Checking's sentences: each diagnosis worded in Spanish and English, entry names, one-line
notation, and student text escaped in Markdown feedback."""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.templates.feedback_text import (
    describe, describe_all, entry_name, escape_markdown, line_text, printable, words,
)

m1, m3, g, L3, l3 = sp.symbols("m1 m3 g L3 l3", positive=True)
theta2, theta3, d1_ddot = sp.symbols("theta2 theta3 d1_ddot", real=True)


def test_textbook_notation_on_one_line():
    joints = {theta2: "2", theta3: "3"}
    assert line_text(m1 * d1_ddot) == "m₁ d̈₁"
    assert line_text(g * m3 * (L3 + l3) * sp.cos(theta2), joints) == "m₃ g (L₃ + l₃) c₂"
    assert line_text(sp.Rational(3, 20) * sp.Symbol("m") * sp.Symbol("R") ** 2) == "3/20 m R²"
    assert line_text(sp.cos(theta2 + theta3), joints) == "c₂₃"


def test_entry_names_follow_the_textbook():
    assert entry_name("M", (1, 1)) == "M_{1,1}"
    assert entry_name("tau", (2,)) == "τ_{2}"
    assert entry_name("inertia.1", (1, 2), "latex") == r"\mathbf{I}^{1}_{1,2}"


def test_every_diagnosis_kind_has_a_sentence_in_both_languages():
    es, en = words("es")["feedback"], words("en")["feedback"]
    assert set(es) == set(en)
    assert {"not_finite", "failed", "missing_term", "entry"} <= set(es)
    assert words("es")["verdicts"]["incorrect"] == "incorrecta"


def test_sentences_fill_data_terms_and_entries():
    assert describe(Diagnosis("factor", data={"factor": sp.Rational(1, 2)}), "en") == \
        "the whole expression has an extra factor 1/2"
    entry = Diagnosis("missing_term", terms=(m1,), entry=(1, 1), data={"result": "M"})
    assert describe(entry, "en") == "M_{1,1}: the term m₁ is missing"
    assert describe(entry, "en", "latex") == "$M_{1,1}$: the term $m_{1}$ is missing"
    assert describe_all([Diagnosis("sign"), Diagnosis("transposed")], "en") == \
        "the sign of the whole expression is wrong; the matrix is transposed"
    assert describe(Diagnosis("not_finite"), "en") == "the answer is not a finite number (too large, or undefined)"


def test_student_text_in_a_markdown_sentence_is_escaped():
    found = Diagnosis("parse_error", data={"message": "unexpected '<'", "position": 3,
                                           "excerpt": "<script>$\\input{x}$"})
    text = describe(found, "en", "latex")
    assert "<script>" not in text and "\\<script\\>" in text and "\\$\\\\input\\{x\\}\\$" in text
    assert describe(found, "en") .endswith("near “<script>$\\input{x}$”)")


def test_escape_markdown_neutralises_headings_html_math_and_line_breaks():
    assert escape_markdown("Ana López") == "Ana López"
    assert escape_markdown("# x\n## y") == "\\# x \\#\\# y"
    assert escape_markdown("[a](http://x) & `b`") == "\\[a\\](http\\://x) \\& \\`b\\`"


def test_escape_markdown_leaves_no_autolink():
    assert escape_markdown("https://evil.example.com/login") == "https\\://evil.example.com/login"
    assert escape_markdown("see WWW.evil.example.com") == "see WWW\\.evil.example.com"
    assert escape_markdown("ana@evil.example.com") == "ana\\@evil.example.com"
    assert escape_markdown("answers/a.yaml: 0.5") == "answers/a.yaml: 0.5"   # nothing else changes


def test_printable_text_carries_no_terminal_escape_sequences():
    assert printable("Ana\x1b[2J\x07 López\tx") == "Ana\ufffd[2J\ufffd López\tx"


def test_an_answer_past_its_files_budget_says_so_in_both_languages():
    past = Diagnosis("file_timeout", data={"seconds": 60.0})
    assert describe(past, "en") == "not graded: grading this answer file used up its time (limit 60 s)"
    assert describe(past, "es") == ("sin calificar: la calificación de este archivo de respuestas "
                                    "agotó su tiempo (límite de 60 s)")
