"""Markdown and HTML from hostile exercise files, and the commands' --timeout.

Text from a file (title, statement, frame name, math inside ``$...$``) never becomes raw
HTML, a heading or a link in ``render --format md|html``; ``--timeout`` stops a slow
command with one message that names the stage, exit code 3, no traceback.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from hostile.conftest import assert_clean_error

ROBOTS = Path(__file__).resolve().parents[2] / "exercises" / "robots"
TAG = "<script>alert(1)</script>"
IMAGE = "<img src=x onerror=alert(1)>"


def _exercise(folder: Path, *, title: str, statement: str, frame: str) -> Path:
    def quoted(text: str) -> str:
        return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    path = folder / "hostile.yaml"
    path.write_text(f"""id: hostile
number: 1
kind: body
title: {{es: {quoted(title)}, en: {quoted(title)}}}
statement: {{es: {quoted(statement)}, en: {quoted(statement)}}}
body:
  shape: cone
  dimensions: {{radius: R, height: h}}
  mass: m
frames:
  {quoted(frame)}: {{origin: [0, 0, 0]}}
want: [mass, inertia]
""", encoding="utf-8")
    return path


@pytest.fixture
def hostile(tmp_path):
    return _exercise(
        tmp_path,
        title=f"Cono {TAG} $x{TAG}$ [link](http://evil.example)",
        statement=f"Sea {IMAGE} y $a {IMAGE} [b](javascript:alert(1))$.\n===\n# heading\n"
                  f"<a href='x'>a</a>",
        frame="F<script>")


def _tags(markdown: str) -> list[str]:
    """What a Markdown renderer would pass through as raw HTML: '<' then a tag name."""
    return re.findall(r"(?<!\\)<[A-Za-z/!?][^>\n]*>?", markdown)


def test_markdown_gets_no_html_heading_or_link_from_a_file(hostile, robodyn):
    result = robodyn("render", str(hostile), "--format", "md")
    assert result.returncode == 0, result.stderr
    md = result.stdout
    assert _tags(md) == []
    assert not re.search(r"(?<!\\)\]\(", md.replace("](hostile", ""))   # no link syntax
    headings = [line for line in md.splitlines() if line.startswith("#")]
    assert all(line.startswith(("# ", "## ", "### ", "#### ")) for line in headings)
    assert not any("heading" in line for line in headings)
    assert "\n===" not in md
    assert "< script>alert(1)< /script>" in md     # the math still shows the text


def test_markdown_frame_names_stay_text(hostile, robodyn):
    md = robodyn("render", str(hostile), "--format", "md").stdout
    assert r"\{F< script>\}" in md and _tags(md) == []


def test_html_gets_no_element_from_a_file(hostile, robodyn):
    result = robodyn("render", str(hostile), "--format", "html")
    assert result.returncode == 0, result.stderr
    html = result.stdout
    assert "<script" not in html and "<img src=x" not in html and "<a href='x'" not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert html.count("<h2") == 2         # the contents and the exercise, nothing added
    assert html.count("<h1") == 1


def test_html_shows_math_it_cannot_read_as_text(tmp_path, robodyn):
    path = _exercise(tmp_path, title="Cono", statement=r"Sea $\frac$ y $^$ y $\left($.",
                     frame="1")
    result = robodyn("render", str(path), "--format", "html")
    assert result.returncode == 0, result.stderr
    assert "<mtext>\\frac</mtext>" in result.stdout


def test_render_timeout_names_the_stage(robodyn):
    result = robodyn("render", str(ROBOTS / "panda.yaml"), "--form", "readable",
                     "--format", "md", "--timeout", "1", "--no-cache")   # never served solved
    assert_clean_error(result, code=3, says="time limit of 1 s reached while solving robot-panda")


def test_solve_timeout_names_the_stage(robodyn):
    result = robodyn("solve", str(ROBOTS / "panda.yaml"), "--form", "readable", "--timeout", "1",
                     "--no-cache")
    assert_clean_error(result, code=3, says="time limit of 1 s reached while solving robot-panda")


def test_a_negative_timeout_is_a_usage_error(robodyn):
    result = robodyn("render", str(ROBOTS / "panda.yaml"), "--timeout", "-1")
    assert_clean_error(result, code=2, says="must be 0 (no limit)")


# --------------------------------------------------------------------------- output paths

def test_render_never_writes_over_an_answer_file_in_the_rendered_folder(robodyn, tmp_path):
    _exercise(tmp_path, title="Cono", statement="Un cono.", frame="1")
    answers = tmp_path / "S01.yaml"
    answers.write_text("student: {id: S01}\nanswers: {hostile: {mass: m}}\n", encoding="utf-8")
    result = robodyn("render", str(tmp_path), "--format", "md", "-o", str(answers))
    assert_clean_error(result, code=2, says="refusing to overwrite the input file")
    assert answers.read_text(encoding="utf-8").startswith("student: {id: S01}")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["S01.yaml", "hostile.yaml"]


def test_render_never_replaces_a_device(robodyn, tmp_path):
    _exercise(tmp_path, title="Cono", statement="Un cono.", frame="1")
    fifo = tmp_path / "out.md"
    import os
    os.mkfifo(fifo)
    result = robodyn("render", str(tmp_path / "hostile.yaml"), "--format", "md", "-o", str(fifo))
    assert_clean_error(result, code=2, says="not a regular file")
    assert not fifo.is_file() and fifo.exists()


@pytest.mark.parametrize("value", ["nan", "inf", "1e20", "1e400"])
def test_a_timeout_no_timer_can_hold_is_a_usage_error(robodyn, value):
    result = robodyn("solve", str(ROBOTS.parent / "unidad05" / "u05-e03.yaml"), "--timeout", value)
    assert_clean_error(result, code=2, says="must be 0 (no limit) or a number of seconds up to")


def test_text_inside_math_cannot_carry_a_tag_or_a_link(robodyn, tmp_path):
    statement = r"a $\text{<img src=x onerror=alert(1)>}$ b $\text{[x](http://evil.example)}$"
    _exercise(tmp_path, title="Cono", statement=statement, frame="1")
    result = robodyn("solve", str(tmp_path / "hostile.yaml"), "--format", "md")
    assert result.returncode == 0, result.stderr
    assert "<img" not in result.stdout and "](http" not in result.stdout
