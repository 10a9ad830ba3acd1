r"""Solutions -> documents: text (terminal), Markdown, LaTeX, PDF, HTML; Spanish or English.

In: :class:`~robodyn.solvers.steps.Solution` objects. Out: a string, or a file written
atomically. The pipeline is ``solution_blocks`` (format-neutral, :mod:`.blocks`) -> one
converter per format (inline text, equations) -> the Jinja templates ``templates/<fmt>/``.

- ``render_solution(solution, fmt, lang)``: one exercise (no figures, except embedded in html).
- ``render_document(solutions, fmt, lang, title=, with_solutions=, out=)``: the whole set
  with a title block and table of contents; with ``out`` the file (and its figures, next to
  it) is written and its path returned, otherwise the text is returned (``pdf`` needs ``out``).
"""

from __future__ import annotations

import tempfile
import unicodedata
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

import jinja2
from markupsafe import Markup

from robodyn.solvers.errors import OutputError
from robodyn.templates.notation import latex, unicode_block
from robodyn.solvers.output_files import bounded_name, write_atomic
from robodyn.solvers.time_limit import stage
from robodyn.templates.blocks import TEMPLATES, Block, catalog, exercise_joints, solution_blocks
from robodyn.templates.html_math import inline_mathml, rows_mathml
from robodyn.templates.inline import html_text, latex_to_unicode, md_text, one_line, plain_text, tex_text
from robodyn.templates.units_text import unit_unicode

__all__ = ["FORMATS", "render_solution", "render_document", "write_atomic"]

FORMATS = ("text", "md", "tex", "pdf", "html")


def _environment(fmt: str) -> jinja2.Environment:
    folder = TEMPLATES / fmt
    if fmt == "tex":
        return jinja2.Environment(
            loader=jinja2.FileSystemLoader(folder), undefined=jinja2.StrictUndefined,
            block_start_string=r"\BLOCK{", block_end_string="}",
            variable_start_string=r"\VAR{", variable_end_string="}",
            comment_start_string=r"\#{", comment_end_string="}",
            trim_blocks=True, lstrip_blocks=True, autoescape=False, keep_trailing_newline=True)
    return jinja2.Environment(loader=jinja2.FileSystemLoader(folder),
                              undefined=jinja2.StrictUndefined, trim_blocks=True,
                              lstrip_blocks=True, autoescape=fmt == "html",
                              keep_trailing_newline=True)


_SUFFIX = {"tex": "tex", "md": "md", "html": "html", "text": "txt"}


def _template(fmt: str, name: str) -> jinja2.Template:
    return _environment(fmt).get_template(f"{name}.{_SUFFIX[fmt]}")


# -- per-format conversion of inline text and equations ------------------------------------
def _visible_width(text: str) -> int:
    return sum(0 if unicodedata.combining(ch) else 1 for ch in text)


def _text_table(table, joints) -> str:
    """A table (the DH parameters) in aligned columns for the terminal."""
    columns, rows = table
    cells = [[latex_to_unicode(c) for c in columns]]
    cells += [[c if isinstance(c, str) else latex_to_unicode(latex(c, joints=joints)) for c in row]
              for row in rows]
    widths = [max(_visible_width(row[k]) for row in cells) for k in range(len(columns))]

    def line(row):
        return "  ".join(cell + " " * (width - _visible_width(cell)) for cell, width in zip(row, widths))
    rule = "  ".join("─" * width for width in widths)
    return "\n".join([line(cells[0]), rule] + [line(row) for row in cells[1:]])


def _text_chain(chain, joints) -> str:
    """A chain for the terminal: ``lhs = rhs`` then ``= form`` lines under the ``=``."""
    if chain.table is not None:
        return _text_table(chain.table, joints)
    if chain.quantities is not None:
        return ", ".join(latex_to_unicode(part) for part in chain.quantities)
    if chain.assignments is not None:
        return "\n".join(f"{latex_to_unicode(lhs)} = {latex_to_unicode(latex(expr, joints=joints))}"
                         for lhs, expr in chain.assignments)
    head = latex_to_unicode(chain.lhs) if chain.lhs else ""
    lines = [f"{head} = {latex_to_unicode(chain.rhs)}"] if chain.rhs else []
    indent = " " * (_visible_width(head) + 1)
    beside_head = not chain.rhs and bool(head)    # the first form goes next to the lhs
    shown_before = lines[0] if lines else ""
    unit = unit_unicode(chain.unit or "")
    for number, form in enumerate(chain.forms, start=1):
        block, baseline = unicode_block(form, joints=joints)
        if "\n".join(block) == shown_before:
            continue
        shown_before = "\n".join(block)
        if unit and number == len(chain.forms):   # the result's unit beside it
            block = [line + (" " + unit if index == baseline else "")
                     for index, line in enumerate(block)]
        for index, line in enumerate(block):
            if index == baseline:
                lines.append((f"{head} = " if beside_head else indent + "= ") + line)
            else:
                lines.append(indent + "  " + line)
        beside_head = False
    return "\n".join(line.rstrip() for line in lines if line.strip())


@dataclass(frozen=True)
class _Shown:
    """A block as a template sees it."""

    kind: str
    text: Any = ""
    rows: tuple[str, ...] = ()
    math: Any = ""


def _convert(block: Block, fmt: str, joints) -> _Shown | None:
    rows = block.chain.rows if block.chain else ()
    if fmt == "html":
        if block.kind in ("equation", "definitions"):
            return _Shown(block.kind, Markup(html_text(block.text, inline_mathml, trusted=True)),
                          rows, Markup(rows_mathml(rows)))
        return _Shown(block.kind, Markup(html_text(block.text, inline_mathml,
                                                   trusted=block.kind != "text")))
    if fmt == "text":
        if block.kind == "definitions":
            return None      # the terminal shows whole matrices, no named entries
        if block.kind == "equation":
            return _Shown(block.kind, "", rows, _text_chain(block.chain, joints))
        return _Shown(block.kind, plain_text(block.text))
    escape = tex_text if fmt == "tex" else md_text
    text = escape(block.text, trusted=block.kind != "text")
    if block.kind == "text" and fmt == "md" and text.strip():
        text = f"*{text.strip()}*"
    return _Shown(block.kind, text, rows)


def _untrusted(text: str, fmt: str) -> Any:
    if fmt == "tex":
        return tex_text(text)
    if fmt == "md":
        return md_text(text)
    if fmt == "html":
        return Markup(html_text(text, inline_mathml))
    return plain_text(text)


def _statement(text: str, fmt: str) -> Any:
    if not text.strip():
        return ""
    if fmt == "md":
        paragraphs = [p.strip() for p in text.strip().split("\n\n") if p.strip()]
        return "\n\n".join(f"*{md_text(p)}*" for p in paragraphs)
    return _untrusted(text.strip(), fmt)


def _heading(exercise, lang: str, word_key: str) -> str:
    words = catalog(lang).document
    number = exercise.number if exercise.number is not None else exercise.id
    return f"{words[word_key]} {number}"


def _exercise_context(solution, fmt: str, lang: str, *, with_solutions: bool,
                      figure: dict | None) -> dict[str, Any]:
    exercise = solution.exercise
    heading = _heading(exercise, lang, "exercise")
    title = one_line(exercise.title.get(lang).strip())
    if title:
        heading = f"{heading}. {title}"
    joints = exercise_joints(exercise)
    blocks = []
    if with_solutions:
        for block in solution_blocks(solution, lang):
            shown = _convert(block, fmt, joints)
            if shown is not None:
                blocks.append(shown)
    return {
        "heading": _untrusted(heading, fmt),
        "plain_heading": heading,
        "anchor": "ex-" + "".join(ch if ch.isalnum() else "-" for ch in str(exercise.id)),
        "statement": _statement(exercise.statement.get(lang), fmt),
        "solution_heading": _heading(exercise, lang, "solution"),
        "blocks": blocks,
        "figure": figure,
    }


def render_solution(solution, fmt: str, lang: str = "es") -> str:
    """One exercise (heading, statement, solution) as ``text``, ``md``, ``tex`` (a body
    fragment for a document made with ``templates/tex/document.tex``) or ``html`` (a
    ``<section>``; its figure embedded)."""
    if fmt not in ("text", "md", "tex", "html"):
        raise OutputError(f"unknown format {fmt!r} for one exercise (text, md, tex or html)")
    figure = _html_figure(solution, lang) if fmt == "html" else None
    context = _exercise_context(solution, fmt, lang, with_solutions=True, figure=figure)
    return _template(fmt, "exercise").render(context)


# -- figures ----------------------------------------------------------------------------------
def _caption(solution, lang: str) -> str:
    words = catalog(lang).document
    return words["robot_figure"] if solution.exercise.kind == "robot" else words["body_figure"]


def _html_figure(solution, lang: str) -> dict | None:
    from robodyn.templates import figures   # numpy and matplotlib: only for a figure
    svg = figures.figure_svg(solution)
    if svg is None:
        return None
    return {"src": figures.data_uri(svg, "image/svg+xml"), "caption": _caption(solution, lang)}


def _file_figure(solution, lang: str, folder: Path, stem: str, fmt: str,
                 protect: set[Path], used: set[str]) -> dict | None:
    """Write the figure next to the document; ``src`` is relative to it.

    ``used``: the names already written for this document; two ids with one safe name
    (``cone.a``, ``cone-a``) get ``-2``, ``-3``... so each exercise shows its own figure."""
    suffix = "pdf" if fmt == "tex" else "svg"
    from robodyn.templates import figures   # numpy and matplotlib: only for a figure
    data = figures.figure_pdf(solution) if fmt == "tex" else figures.figure_svg(solution)
    if data is None:
        return None
    exercise_id = str(solution.exercise.id)
    safe_id = bounded_name("".join(ch if ch.isalnum() or ch in "-_" else "-" for ch in exercise_id),
                           exercise_id)
    base = f"{stem}-{safe_id}"
    candidate, n = base, 1
    while f"{candidate}.{suffix}".casefold() in used:   # case-insensitive file systems
        n += 1
        candidate = f"{base}-{n}"
    name = f"{candidate}.{suffix}"
    used.add(name.casefold())
    write_atomic(folder / name, data, protect=protect)
    caption = _caption(solution, lang)
    return {"src": name, "caption": tex_text(caption) if fmt == "tex" else caption}


# -- documents --------------------------------------------------------------------------------
def _document_text(solutions, fmt: str, lang: str, title: str | None, with_solutions: bool,
                   figure_for) -> str:
    words = catalog(lang).document
    if title is None:
        title = words["default_title"] if with_solutions else words["problem_sheet_title"]
    title = one_line(title)
    contexts = [_exercise_context(s, fmt, lang, with_solutions=with_solutions,
                                  figure=figure_for(s)) for s in solutions]
    exercise_template = _template(fmt, "exercise")
    exercises = [exercise_template.render(c) for c in contexts]
    if fmt == "html":
        exercises = [Markup(e) for e in exercises]
    return _template(fmt, "document").render(
        title=_untrusted(title, fmt), contents=words["contents"], babel=words["babel"],
        lang=lang, exercises=exercises,
        toc=[{"heading": c["heading"], "anchor": c["anchor"]} if fmt == "html"
             else c["heading"] for c in contexts])


def render_document(solutions, fmt: str, lang: str = "es", *, title: str | None = None,
                    with_solutions: bool = True, out: Path | None = None,
                    protect: Iterable[Path] = ()) -> Path | str:
    """All ``solutions`` in one document (in the order given).

    ``fmt``: text | md | tex | pdf | html. Without ``out`` the document is returned as a
    string (md and tex then have no figures; pdf requires ``out``). With ``out`` the file is
    written atomically, figures next to it (``<stem>-<id>.pdf`` for tex, ``.svg`` for md),
    and its path returned. ``protect``: paths never to overwrite (the inputs).
    """
    if fmt not in FORMATS:
        raise OutputError(f"unknown format {fmt!r} (choose one of {', '.join(FORMATS)})")
    solutions = list(solutions)
    protect = {Path(p) for p in protect}
    if fmt == "pdf":
        if out is None:
            raise OutputError("the pdf format needs an output file (-o FILE.pdf)")
        from robodyn.templates.pdf import check_typesettable, compile_pdf
        check_typesettable(solutions, lang, title)
        with tempfile.TemporaryDirectory(prefix="robodyn-pdf-") as work:
            source = render_document(solutions, "tex", lang, title=title,
                                     with_solutions=with_solutions, out=Path(work) / "document.tex")
            with stage("compiling the PDF"):
                pdf = compile_pdf(Path(source))
            return write_atomic(Path(out), pdf.read_bytes(), protect=protect)
    if out is None:
        figure_for = (lambda s: _html_figure(s, lang)) if fmt == "html" else (lambda s: None)
        return _document_text(solutions, fmt, lang, title, with_solutions, figure_for)
    out = Path(out)
    if fmt in ("tex", "md"):
        used: set[str] = set()
        figure_for = lambda s: _file_figure(s, lang, out.parent, out.stem, fmt, protect, used)
    elif fmt == "html":
        figure_for = lambda s: _html_figure(s, lang)
    else:
        figure_for = lambda s: None
    text = _document_text(solutions, fmt, lang, title, with_solutions, figure_for)
    return write_atomic(out, text, protect=protect)
