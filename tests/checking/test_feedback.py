"""The feedback document of a student, from its Jinja template; student text is escaped."""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.checking.diagnosis import Diagnosis
from robodyn.solvers.checking.results import ItemResult, StudentResult
from robodyn.templates.feedback import feedback_markdown, score_text

m1 = sp.Symbol("m1", positive=True)


def _student(name="Ana", id_="A1", answer="m1", parsed=None):
    items = (ItemResult("e1", "M.1.1", answer, "incorrect", 0, 1, (Diagnosis("missing_term", terms=(m1,)),),
                        (), parsed),
             ItemResult("e1", "G", "[0]", "correct", 1, 1, (), (Diagnosis("within_tolerance"),)),
             ItemResult("e2", "mass", "", "invalid", 0, 2, (Diagnosis("empty"),)))
    return StudentResult(id_, name, "answers/a.yaml", items)


def test_the_document_reads_like_before_with_the_answer_as_written():
    assert feedback_markdown(_student(parsed=m1 + 1), "en") == (
        "# Feedback for Ana (A1)\n\nAnswer file: answers/a.yaml\n\n**Score: 1 out of 4**\n\n"
        "## Exercise e1\n\n### `M.1.1` — incorrect (0 / 1)\n\nAnswer:\n\n$$m_{1} + 1$$\n\n"
        "As written: `m1`\n\n- the term $m_{1}$ is missing\n\n### `G` — correct (1 / 1)\n\nAnswer:\n\n`[0]`\n\n"
        "*Note: agrees within the numeric tolerance, but not exactly (rounded constants?)*\n\n"
        "## Exercise e2\n\n### `mass` — invalid (0 / 2)\n\nAnswer:\n\n—\n\n- empty answer\n")


def test_student_text_cannot_inject_markdown_html_or_tex():
    text = feedback_markdown(_student(name="# Boss\n<script>alert(1)</script> $\\input{/etc/passwd}$",
                                      answer="`x`\n\n# owned"), "en")
    lines = text.splitlines()
    assert [line for line in lines if line.startswith("# ")] == [lines[0]]
    assert "<script>" not in text and "\\<script\\>" in text
    assert "$\\input" not in text and "\\$\\\\input\\{/etc/passwd\\}\\$" in text
    assert "`'x'  # owned`" in text and "\n# owned" not in text


def test_an_answer_that_cannot_be_printed_in_latex_is_shown_as_written():
    class Unprintable(sp.Symbol):
        def _latex(self, printer):
            raise RecursionError("too deep")

    text = feedback_markdown(_student(answer="m1 + x", parsed=Unprintable("x")), "en")
    assert "`m1 + x`" in text and "$$" not in text


def test_scores_read_like_a_teacher_writes_them():
    assert [score_text(v) for v in (9.0, 2 / 3, 0.5, 0)] == ["9", "0.6667", "0.5", "0"]
    # the documents and the table write the gradebook's number, rounded by the one rule
    from robodyn.solvers.checking.report import score_number
    values = (9.0, 2 / 3, 0.5, 0, 1.00004, 0.99996, 12.5, 1e-5)
    assert [score_text(v) for v in values] == [str(score_number(v)) for v in values]
    assert [score_text(v) for v in values[4:]] == ["1", "1", "12.5", "0"]


def test_every_checking_module_imports_first_in_a_fresh_interpreter():
    # the checking package imports the templates that word it; neither may need the other first
    import subprocess
    import sys
    modules = ["robodyn.templates.feedback", "robodyn.templates.class_report", "robodyn.templates.feedback_text", "robodyn.templates.messages",
               *(f"robodyn.solvers.checking.{name}" for name in (
                   "answers", "batch", "check", "class_summary", "departure", "diagnosis", "judge", "keys", "numeric", "outputs",
                   "report", "results", "sampler", "targets"))]
    for module in modules:
        done = subprocess.run([sys.executable, "-c", f"import {module}"], capture_output=True, text=True)
        assert done.returncode == 0, (module, done.stderr[-500:])


def _links(markdown: str) -> list[str]:
    """Link and inline-HTML tokens GitHub-flavoured Markdown (with autolinks) makes of a text."""
    from markdown_it import MarkdownIt
    parser = MarkdownIt("gfm-like")   # linkify on: needs linkify-it-py
    found = []
    for block in parser.parse(markdown):
        found += [t.type for t in block.children or () if t.type in ("link_open", "html_inline")]
    return found


def test_student_names_and_ids_cannot_become_links():
    text = feedback_markdown(_student(name="log in at https://evil.example.com/login",
                                      id_="www.evil.example.com or ana@evil.example.com"), "en")
    title = text.splitlines()[0]
    assert title == ("# Feedback for log in at https\\://evil.example.com/login "
                     "(www\\.evil.example.com or ana\\@evil.example.com)")
    try:
        import linkify_it  # noqa: F401 - markdown_it's autolinks need it
    except ImportError:
        return
    assert _links(text) == []
    assert _links("https://evil.example.com/login") == ["link_open"]   # the parser does link
