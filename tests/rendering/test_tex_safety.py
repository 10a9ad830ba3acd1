r"""The TeX sanitiser (templates/tex_safety.py): whatever a file writes, the math robodyn
puts into LaTeX holds only whitelisted commands, no ``^^``, no active or special
characters, and braces that pair up; compiled by plain pdflatex, hostile math neither
reads a planted secret nor writes a file.
"""

from __future__ import annotations

import os
import random
import re
import shutil
import signal
import subprocess

import pytest
from hypothesis import given, settings, strategies as st

from robodyn.templates.inline import tex_text
from robodyn.templates.tex_safety import (
    ALLOWED_COMMANDS, ALLOWED_SYMBOLS, sanitize_math, tex_escape_text, untypeset_character,
)

# What the sanitiser itself writes besides the whitelist (a refused command's name, carets).
_OWN_WORDS = {"backslash", "textasciicircum", "textbackslash"}
_OWN_SYMBOLS = {"^", "~"}          # \^{} and \~{}: text accents inside \text{...}
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|\\\Z|.", re.S)
DANGEROUS = [
    "^^5c", "^^", "^", "^^^^005c", "\\input", "\\include", "\\openout", "\\write", "\\read",
    "\\def", "\\edef", "\\gdef", "\\let", "\\csname", "\\endcsname", "\\immediate",
    "\\special", "\\catcode", "\\text", "\\frac", "\\left", "\\theta", "\\", "{", "}", "$",
    "%", "#", "&", "~", "_", "`", "'", "\"", "<", ">", "](", "@", " ", "\n", "x", "12",
    "{secret.txt}", "\\(", "\\)", "\\[", "\\]", "\\end{document}", "\\^", "\\{", "\\$",
]


def assert_inert(tex: str) -> None:
    """Only whitelisted control sequences, no ^^, no bare specials, braces paired."""
    assert "^^" not in tex, tex
    depth = 0
    for token in _TOKEN.findall(tex):
        if token.startswith("\\") and token[1:2].isalpha():
            assert token[1:] in ALLOWED_COMMANDS | _OWN_WORDS, (token, tex)
        elif token.startswith("\\"):
            assert token[1:] and token[1] in ALLOWED_SYMBOLS | _OWN_SYMBOLS, (token, tex)
        elif token == "{":
            depth += 1
        elif token == "}":
            depth -= 1
            assert depth >= 0, tex
        else:
            assert token not in "%#&$~\x00\x7f", (token, tex)
    assert depth == 0, tex


@settings(max_examples=500, deadline=None)
@given(st.text(max_size=60))
def test_random_math_comes_out_inert(math):
    assert_inert(sanitize_math(math))


@settings(max_examples=800, deadline=None)
@given(st.lists(st.sampled_from(DANGEROUS), max_size=25).map("".join))
def test_math_built_from_dangerous_tokens_comes_out_inert(math):
    assert_inert(sanitize_math(math))


@settings(max_examples=400, deadline=None)
@given(st.lists(st.sampled_from(DANGEROUS), max_size=25).map("".join))
def test_text_with_math_from_dangerous_tokens_is_inert(text):
    tex = tex_text(text)
    # outside math everything is escaped; the math segments are inert on their own
    assert "^^" not in tex
    assert_inert(re.sub(r"(?<!\\)\$", "", tex))


def test_refused_commands_print_their_name_and_lose_their_argument():
    assert sanitize_math(r"\input{/etc/passwd}") == r"\backslash\mathrm{input}\{/etc/passwd\}"
    assert sanitize_math(r"\openout5=x") == r"\backslash\mathrm{openout}5=x"
    assert sanitize_math(r"x^^5cinput") == r"x\text{\textasciicircum\textasciicircum}5cinput"


def test_unpaired_braces_are_printed_and_paired_ones_group():
    assert sanitize_math("}a{b}{") == r"\}a{b}\{"
    assert sanitize_math("x^{2}") == "x^{2}"


def test_text_in_math_is_text():
    assert sanitize_math(r"\text{ kg $\input{x}$ }") == (
        r"\text{ kg \$\textbackslash{}input\{x\}\$ }")
    assert sanitize_math(r"\text x") == r"\backslash\mathrm{text} x"


def test_the_whitelist_and_specials_of_ordinary_math_are_unchanged():
    math = r"\frac{3}{10} m R^{2} + \dot{\theta}_2 \cdot \left( a_{1} \right) \quad 5\%"
    assert sanitize_math(math) == math
    assert sanitize_math("a ~ b & c # d") == r"a \  b \& c \# d"
    assert tex_escape_text("50% ~") == r"50\% \~{}"


def test_characters_pdflatex_cannot_print():
    assert untypeset_character("Sección ñ ü ç — “x” … € °") is None
    assert untypeset_character("Cono 😀") == "😀"
    assert untypeset_character("θ") == "θ"


# -- compiled by plain pdflatex ---------------------------------------------------------
SECRET = "SECRET-7c1d-robodyn"
_SAMPLE = [
    r"x^^5cinput{secret.txt}", r"^^5cdef^^5cx{^^5cx}^^5cx", r"\def\x{\x}\x",
    r"\immediate\openout5=written.txt \immediate\write5{x}", r"\catcode`\@=0 @input{secret.txt}",
    r"^^5ccatcode`^^5c|=0 |input{secret.txt}", r"\csname input\endcsname{secret.txt}",
    r"}\input{secret.txt}{", r"\text{$\input{secret.txt}$}", r"^^5C^^69nput{secret.txt}",
    r"\)\input{secret.txt}\(", r"\special{x}\let\a\input \a{secret.txt}",
]


def _sample() -> list[str]:
    generator = random.Random(20261215)
    built = ["".join(generator.choice(DANGEROUS) for _ in range(12)) for _ in range(8)]
    return _SAMPLE + built


@pytest.mark.skipif(not (shutil.which("pdflatex") and shutil.which("pdftotext")),
                    reason="needs pdflatex and poppler's pdftotext")
def test_hostile_math_compiled_by_plain_pdflatex_reads_and_writes_nothing(tmp_path):
    (tmp_path / "secret.txt").write_text(SECRET + "\n", encoding="utf-8")
    body = "\n\n".join(f"Case {n}: ${sanitize_math(math)}$ and {tex_text(math)}"
                       for n, math in enumerate(_sample()))
    (tmp_path / "doc.tex").write_text(
        "\\documentclass{article}\\usepackage[T1]{fontenc}\\usepackage{amsmath,amssymb}\n"
        "\\begin{document}\n" + body + "\n\nEND-OF-CASES\n\\end{document}\n", encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if k not in ("openin_any", "openout_any")}
    process = subprocess.Popen(["pdflatex", "-no-shell-escape", "-interaction=nonstopmode",
                                "doc.tex"], cwd=tmp_path, env=env, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               start_new_session=True)
    try:
        process.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        pytest.fail("pdflatex ran for more than 60 s on the sanitised sample")
    text = subprocess.run(["pdftotext", str(tmp_path / "doc.pdf"), "-"], capture_output=True,
                          text=True, check=True).stdout
    assert "END-OF-CASES" in text and "Case 19" in text
    assert SECRET not in text
    assert sorted(p.name for p in tmp_path.iterdir() if p.suffix not in (".aux", ".log",
                                                                          ".pdf", ".tex")) \
        == ["secret.txt"]
