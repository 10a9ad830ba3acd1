r"""A student's checked answers -> their feedback document: Markdown, HTML or LaTeX (for PDF).

In: a :class:`~robodyn.solvers.checking.results.StudentResult`, a language, the answer keys
(for the step where the student's work departs, ``AnswerKey.departures``) and ``reveal``
(show the key's value at that step). Out: the text of ``templates/feedback/student.<fmt>``:
the student, the score, then per exercise each item with its verdict and points, the answer
as written and in textbook notation, the sentences of what is wrong (and, for a
follow-through answer, the earlier answers it is consistent with), and the step of the
worked solution where the student's result first departs from the key.

One format-neutral context is built once (sentences with ``$...$`` math); each format
converts it: Markdown keeps it, HTML turns the math into MathML (:mod:`.html_math`, as the
solution HTML does) and escapes the text, LaTeX escapes the text character by character.
Everything the student wrote (name, id, file name, exercise and item names, the answer) is
escaped for the format, so it cannot become a heading, HTML, a link or TeX.
"""

from __future__ import annotations

import functools
import re
import unicodedata
from typing import TYPE_CHECKING, Any, Callable, Mapping

import jinja2
from markupsafe import Markup

from robodyn.solvers.checking.report import score_number
from robodyn.solvers.expressions.greek import GREEK_UNICODE
from robodyn.templates.feedback_text import (
    consistent_sentence, describe, escape_markdown, result_name, words,
)
from robodyn.templates.messages import TEMPLATES, fill, formulas
from robodyn.templates.notation import LatexPrinter, joint_indices, latex
from robodyn.templates.tex_safety import tex_escape_text, untypeset_character

if TYPE_CHECKING:  # the results are only read here (and the checking package imports this one)
    from robodyn.solvers.checking.results import ItemResult, StudentResult

__all__ = ["feedback_markdown", "feedback_html", "feedback_tex", "feedback_document", "score_text",
           "tex_plain", "FEEDBACK_FORMATS"]

FEEDBACK_FORMATS = ("md", "html", "pdf")
# Stands for a "$" of the student's text while a sentence's own $...$ math is split off.
_DOLLAR = "\ue024"


def score_text(value: float) -> str:
    """9.0 -> ``9``, 0.6666666 -> ``0.6667``: the gradebook's number (one rounding rule)."""
    return str(score_number(value))


@functools.lru_cache(maxsize=4)
def _template(name: str) -> jinja2.Template:
    loader = jinja2.FileSystemLoader([TEMPLATES / "feedback", TEMPLATES / "html"])
    if name.endswith(".tex"):
        environment = jinja2.Environment(
            loader=loader, undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True,
            block_start_string=r"\BLOCK{", block_end_string="}", variable_start_string=r"\VAR{",
            variable_end_string="}", comment_start_string=r"\#{", comment_end_string="}",
            autoescape=False, keep_trailing_newline=True)
    else:
        environment = jinja2.Environment(loader=loader, trim_blocks=True, lstrip_blocks=True,
                                         keep_trailing_newline=True, undefined=jinja2.StrictUndefined,
                                         autoescape=name.endswith(".html"))
    return environment.get_template(name)


def _code(text: str) -> str:
    """Text for a code span: no backtick or line break can close it."""
    return " ".join(text.replace("`", "'").splitlines())


def _latex(value: Any, joints) -> str | None:
    """A sympy value in textbook LaTeX; None (shown as written) if it cannot be printed."""
    if value is None:
        return None
    try:
        return latex(value, joints=joint_indices(joints))
    except Exception:  # noqa: BLE001 - one answer that cannot be printed never loses the documents
        return None


def _lines(value: Any, joints) -> list[str] | None:
    """A value broken to the page width (rows of an aligned display); None if unprintable."""
    from robodyn.templates.layout import TEXT_WIDTH, EntryNamer, break_form
    if value is None:
        return None
    try:
        broken = break_form(value, LatexPrinter({"joint_indices": joint_indices(joints)}),
                            EntryNamer(), TEXT_WIDTH - 6)
    except Exception:  # noqa: BLE001 - as _latex
        return None
    if broken.definitions:            # a matrix too wide for the page: one line, as written
        whole = _latex(value, joints)
        return [whole] if whole is not None else None
    return broken.lines


# --------------------------------------------------------------------------- the context

def _departure(item: ItemResult, key, lang: str, reveal: bool, escape) -> dict | None:
    """Where the item's work departs: the result named, its step (section, sentence, formula)
    and, with ``reveal``, the key's value there."""
    from robodyn.templates.blocks import catalog as step_catalog, fill as step_fill
    if item.departs is None or item.verdict == "correct":
        return None
    doc = words(lang)["feedback_document"]
    name = result_name(item.departs, "latex")
    shown_name = f"${name}$" if name else escape(item.departs)
    found = (getattr(key, "departures", None) or {}).get(item.departs) if key is not None else None
    result = {"heading": doc["departs"], "at": fill(doc["departs_at"], {"name": shown_name}),
              "section": None, "sentence": None, "formula": None,
              "value": None, "value_word": doc["key_value"], "no_step": doc["no_step"], "found": found is not None}
    if found is None:
        return result
    indices = joint_indices(item.joints)
    prose = step_catalog(lang)
    values = dict(found.labels)

    def filled(template: str | None, values: Mapping) -> str | None:
        if not template:
            return None
        try:
            return step_fill(template, values, joints=indices)
        except Exception:  # noqa: BLE001 - a sentence quoting data the key did not keep
            return None

    if found.section is not None:
        result["section"] = filled(prose.sections.get(found.section), dict(found.section_labels))
    result["sentence"] = filled(prose.steps.get(found.step), values)
    formula = formulas().get(found.step) or {}
    lhs, rhs = filled(formula.get("lhs"), values), filled(formula.get("rhs"), values)
    if lhs and rhs:
        result["formula"] = f"{lhs} = {rhs}"
    elif lhs or rhs:
        result["formula"] = lhs or rhs
    if reveal:
        value = _latex(found.value, item.joints)
        if value is not None:
            left = name or lhs
            result["value"] = f"{left} = {value}" if left else value
            result["value_lines"] = ([f"{left} &= {line}" if n == 0 and left else rf"&\quad {line}"
                                      if left else line for n, line in enumerate(lines)]
                                     if (lines := _lines(found.value, item.joints)) else None)
    return result


def _item(item: ItemResult, lang: str, prose, keys, reveal: bool, parsed: Mapping, escape) -> dict:
    verdicts = prose["verdicts"]
    consistent = ""
    if item.consistent_with:
        consistent = consistent_sentence(item.consistent_with, lang, "latex", parsed, item.joints, escape)
    return {"path": item.item, "verdict": verdicts.get(item.verdict, item.verdict), "kind": item.verdict,
            "score": score_text(item.score), "max_score": score_text(item.max_score),
            "latex": _latex(item.parsed, item.joints), "lines": _lines(item.parsed, item.joints),
            "written": item.answer,
            "diagnoses": [describe(d, lang, "latex", item.joints, escape) for d in item.diagnoses],
            "consistent": consistent,
            "note": "; ".join(describe(d, lang, "latex", item.joints, escape) for d in item.notes),
            "departure": _departure(item, (keys or {}).get(item.exercise), lang, reveal, escape)}


def _context(student: StudentResult, lang: str, keys, reveal: bool, escape) -> dict:
    prose = words(lang)
    doc = prose["feedback_document"]
    exercises: list[dict] = []
    parsed = {}
    for item in student.items:
        if item.parsed is not None:
            parsed.setdefault((item.exercise, item.item), item.parsed)
    for item in student.items:
        if not exercises or exercises[-1]["id"] != item.exercise:
            exercises.append({"id": item.exercise, "answers": []})
        own = {path: value for (exercise, path), value in parsed.items() if exercise == item.exercise}
        exercises[-1]["answers"].append(_item(item, lang, prose, keys, reveal, own, escape))
    return {"doc": doc, "exercises": exercises, "lang": lang, "student": student,
            "score": fill(doc["score"], {"score": score_text(student.score),
                                         "max_score": score_text(student.max_score)})}


# --------------------------------------------------------------------------- Markdown

def feedback_markdown(student: StudentResult, lang: str = "es", *, keys: Mapping | None = None,
                      reveal: bool = False) -> str:
    """The feedback document of one student (Markdown with LaTeX math)."""
    context = _context(student, lang, keys, reveal, escape_markdown)
    doc = context["doc"]
    for exercise in context["exercises"]:
        exercise["heading"] = fill(doc["exercise"], {"exercise": escape_markdown(exercise["id"])})
        for item in exercise["answers"]:
            item["path"], item["code"] = _code(item["path"]), _code(item["written"])
    return _template("student.md").render(
        **context,
        title=fill(doc["title"], {"name": escape_markdown(student.name or student.id),
                                  "id": escape_markdown(student.id)}),
        source=fill(doc["source"], {"source": escape_markdown(student.source)}),
        answer_word=doc["answer"], note_word=doc["note"])


# --------------------------------------------------------------------------- HTML

def _protect(text: str) -> str:
    """A student's text inside a sentence: its ``$`` cannot open math (restored after)."""
    return text.replace("$", _DOLLAR)


def _html(sentence: str | None) -> Markup | None:
    """A sentence with ``$...$`` math -> HTML: text escaped, math as MathML."""
    from robodyn.templates.html_math import inline_mathml
    from robodyn.templates.inline import html_text
    if sentence is None:
        return None
    return Markup(html_text(sentence, inline_mathml, trusted=True).replace(_DOLLAR, "&#36;"))


def _html_display(lines: list[str] | None, whole: str | None) -> Markup | None:
    from robodyn.templates.html_math import rows_mathml
    if lines and len(lines) > 1:
        return Markup(rows_mathml([line if "&" in line else f"& {line}" if n == 0 else rf"&\quad {line}"
                                   for n, line in enumerate(lines)]))
    if whole is None:
        return None
    from latex2mathml.converter import convert
    try:
        return Markup(convert(whole, display="block"))
    except Exception:  # noqa: BLE001 - math latex2mathml cannot read: shown inline as text
        return _html(f"${whole}$")


def feedback_html(student: StudentResult, lang: str = "es", *, keys: Mapping | None = None,
                  reveal: bool = False) -> str:
    """The feedback document of one student as a self-contained HTML page (MathML, no network)."""
    context = _context(student, lang, keys, reveal, _protect)
    doc = context["doc"]
    for exercise in context["exercises"]:
        exercise["heading"] = fill(doc["exercise"], {"exercise": exercise["id"]})
        for item in exercise["answers"]:
            item["math"] = _html_display(item["lines"], item["latex"])
            item["diagnoses"] = [_html(line) for line in item["diagnoses"]]
            item["consistent"] = _html(item["consistent"]) if item["consistent"] else ""
            item["note"] = _html(item["note"]) if item["note"] else ""
            departure = item["departure"]
            if departure is not None:
                for field in ("at", "section", "sentence"):
                    departure[field] = _html(departure[field])
                departure["formula"] = _html_display(None, departure["formula"])
                departure["value"] = _html_display(departure.get("value_lines"), departure["value"])
    return _template("student.html").render(
        **context, title=fill(doc["title"], {"name": student.name or student.id, "id": student.id}),
        source=fill(doc["source"], {"source": student.source}))


# --------------------------------------------------------------------------- LaTeX (PDF)

_TEX_CHARS = {"−": "$-$", "×": r"$\times$", "·": r"$\cdot$", "≤": r"$\leq$", "≥": r"$\geq$",
              "≠": r"$\neq$", "≈": r"$\approx$", "∫": r"$\int$", "∂": r"$\partial$", "√": r"$\surd$",
              "→": r"$\to$", "\ufffd": "?"}
_TEX_GREEK = {char: rf"$\{name}$" for name, char in GREEK_UNICODE.items()}
_SCRIPT = {"<sub>": r"\textsubscript{%s}", "<super>": r"\textsuperscript{%s}"}
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")


def _tex_char(char: str) -> str:
    if untypeset_character(char) is None:
        return tex_escape_text(char)
    if char in _TEX_CHARS or char in _TEX_GREEK:
        return _TEX_CHARS.get(char) or _TEX_GREEK[char]
    decomposition = unicodedata.decomposition(char).split()
    if len(decomposition) == 2 and decomposition[0] in _SCRIPT:
        inner = chr(int(decomposition[1], 16))
        return _SCRIPT[decomposition[0]] % _tex_char(inner)
    parts = unicodedata.normalize("NFD", char)
    if len(parts) == 2 and parts[1] == "\u0307" and untypeset_character(parts[0]) is None:
        return r"\.{%s}" % tex_escape_text(parts[0])
    if len(parts) == 2 and parts[1] == "\u0308" and untypeset_character(parts[0]) is None:
        return r"\"{%s}" % tex_escape_text(parts[0])
    return "?"


def tex_plain(text: str) -> str:
    r"""Any text for TeX's text mode: every special printed, none acted on; a character
    pdflatex cannot print written with a command (``τ`` -> ``$\tau$``, ``₁`` ->
    ``\textsubscript{1}``) or as ``?``.

    >>> tex_plain(r"\input{/etc/passwd} τ₁ 雷")
    '\\textbackslash{}input\\{/etc/passwd\\} $\\tau$\\textsubscript{1} ?'
    """
    text = unicodedata.normalize("NFC", _CONTROL.sub("", " ".join(text.splitlines())))
    out, chars = [], list(text)
    for n, char in enumerate(chars):
        if char == "\u0307" and out:          # a combining dot after a letter: q̇
            continue
        if n + 1 < len(chars) and chars[n + 1] in "\u0307\u0308" and untypeset_character(char) is None:
            out.append((r"\.{%s}" if chars[n + 1] == "\u0307" else r"\"{%s}") % tex_escape_text(char))
            continue
        out.append(_tex_char(char))
    return "".join(out)


def _tex_verbatim(text: str) -> str:
    """An answer as written, in typewriter type, breakable after operators and commas."""
    escaped = tex_plain(text)
    return re.sub(r"([+\-*/,=;)\] ])", r"\1\\allowbreak{}", escaped)


def _tex(sentence: str | None) -> str | None:
    """A sentence with ``$...$`` math -> LaTeX: the math kept, the text escaped."""
    from robodyn.templates.inline import split_math
    if sentence is None:
        return None
    parts = []
    for is_math, segment in split_math(sentence):
        if is_math:
            parts.append(f"${segment}$")
        else:
            parts.append(r"\$".join(tex_plain(piece) for piece in segment.split(_DOLLAR)))
    return "".join(parts)


def _tex_display(lines: list[str] | None, whole: str | None) -> str | None:
    if lines and len(lines) > 1:
        rows = [line if "&" in line else f"& {line}" if n == 0 else rf"&\quad {line}"
                for n, line in enumerate(lines)]
        return r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"
    return whole


def feedback_tex(student: StudentResult, lang: str = "es", *, keys: Mapping | None = None,
                 reveal: bool = False) -> str:
    """The feedback document of one student as a LaTeX source (compiled by :mod:`.pdf`)."""
    context = _context(student, lang, keys, reveal, _protect)
    doc = context["doc"]
    for exercise in context["exercises"]:
        exercise["heading"] = fill(doc["exercise"], {"exercise": tex_plain(exercise["id"])})
        for item in exercise["answers"]:
            item["path"] = tex_plain(item["path"])
            item["written"] = _tex_verbatim(item["written"]) if item["written"].strip() else ""
            item["verdict"] = tex_plain(item["verdict"])
            item["math"] = _tex_display(item["lines"], item["latex"])
            item["diagnoses"] = [_tex(line) for line in item["diagnoses"]]
            item["consistent"] = _tex(item["consistent"]) if item["consistent"] else ""
            item["note"] = _tex(item["note"]) if item["note"] else ""
            departure = item["departure"]
            if departure is not None:
                for field in ("heading", "value_word", "no_step"):
                    departure[field] = tex_plain(departure[field])
                for field in ("at", "section", "sentence"):
                    departure[field] = _tex(departure[field])
                departure["value"] = _tex_display(departure.get("value_lines"), departure["value"])
    from robodyn.templates.messages import catalog
    babel = catalog(lang)["document"]["babel"]
    words_tex = {name: tex_plain(value) for name, value in doc.items() if isinstance(value, str)}
    return _template("student.tex").render(
        **{**context, "doc": words_tex, "score": tex_plain(context["score"])}, babel=babel,
        title=tex_plain(fill(doc["title"], {"name": student.name or student.id, "id": student.id})),
        source=tex_plain(fill(doc["source"], {"source": student.source})))


def feedback_document(student: StudentResult, fmt: str, lang: str = "es", *,
                      keys: Mapping | None = None, reveal: bool = False) -> str:
    """The document of ``fmt`` (``md``, ``html``; ``tex`` is the source of a PDF)."""
    render: Callable = {"md": feedback_markdown, "html": feedback_html, "tex": feedback_tex}[fmt]
    return render(student, lang, keys=keys, reveal=reveal)
