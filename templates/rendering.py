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
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, Iterable

import jinja2
from markupsafe import Markup

from robodyn.solvers.errors import OutputError
from robodyn.templates.notation import UnicodePrinter, latex
from robodyn.solvers.output_files import write_atomic
from robodyn.solvers.time_limit import stage
from robodyn.templates.figure_captions import file_figure, html_figure, text_figure
from robodyn.templates.figure_refs import FigureNumbers, figure_numbers, with_figure_numbers
from robodyn.templates.untrusted_text import untrusted_text
from robodyn.templates.blocks import TEMPLATES, Block, catalog, entry_namer, exercise_joints, solution_blocks
from robodyn.templates.html_math import inline_mathml, rows_mathml
from robodyn.templates.inline import html_text, latex_to_unicode, md_text, one_line, plain_text, tex_text
from robodyn.templates.layout import EntryNamer
from robodyn.templates.text_wrap import (
    CONTINUATION, FormBreaker, rendered, text_columns, visible_width, wrap_linear, wrap_prose,
)
from robodyn.templates.statement_values import statement_with_values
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
@dataclass
class _Terminal:
    """What the text format needs to lay out one exercise: the joints (c_i notation), the
    columns to fit, the namer of too-wide matrices' entries and the word "where"."""

    joints: dict
    columns: int
    namer: EntryNamer
    where: str
    named: dict = field(default_factory=dict)    # matrices shown by name, and their names

    @cached_property
    def printer(self) -> UnicodePrinter:
        return UnicodePrinter({"joint_indices": dict(self.joints)})


def _text_table(table, joints) -> str:
    """A table (the DH parameters) in aligned columns for the terminal."""
    columns, rows = table
    cells = [[latex_to_unicode(c) for c in columns]]
    cells += [[c if isinstance(c, str) else latex_to_unicode(latex(c, joints=joints)) for c in row]
              for row in rows]
    widths = [max(visible_width(row[k]) for row in cells) for k in range(len(columns))]

    def line(row):
        return "  ".join(cell + " " * (width - visible_width(cell)) for cell, width in zip(row, widths))
    rule = "  ".join("─" * width for width in widths)
    return "\n".join([line(cells[0]), rule] + [line(row) for row in cells[1:]])


def _placed(blocks, first_prefix: str, indent: str) -> list[str]:
    """The lines of a broken form: its first piece's baseline after ``first_prefix``, the
    other lines of that piece under it, later pieces further in (a continuation)."""
    lines = []
    for number, (block, baseline) in enumerate(blocks):
        for index, line in enumerate(block):
            if number == 0 and index == baseline:
                lines.append(first_prefix + line)
            elif number == 0:
                lines.append(indent + "  " + line)
            else:
                lines.append(indent + "  " + " " * CONTINUATION + line)
    return lines


def _definitions(breaker: FormBreaker, terminal: _Terminal) -> list[str]:
    """The named entries of the matrices too wide for the terminal, each broken to fit."""
    if not breaker.definitions:
        return []
    lines = ["", terminal.where]
    for name, value in breaker.definitions:
        head = terminal.printer.doprint(name)
        width = terminal.columns - visible_width(head) - 3 - CONTINUATION
        entry = FormBreaker(terminal.printer, terminal.namer, width, terminal.named)
        blocks = [rendered(piece) for piece in entry.lines(value)]
        lines += _placed(blocks, f"{head} = ", " " * (visible_width(head) + 1))
    return lines


def _text_chain(chain, terminal: _Terminal) -> str:
    """A chain for the terminal: ``lhs = rhs`` then ``= form`` lines under the ``=``, each
    form broken at its top-level + and − to fit ``terminal.columns``."""
    joints, columns = terminal.joints, terminal.columns
    if chain.table is not None:
        return _text_table(chain.table, joints)
    if chain.quantities is not None:
        return "\n".join(wrap_linear(", ".join(latex_to_unicode(part) for part in chain.quantities),
                                     columns, "  "))
    if chain.assignments is not None:
        lines = []
        for lhs, expr in chain.assignments:
            head = f"{latex_to_unicode(lhs)} = "
            lines += wrap_linear(head + latex_to_unicode(latex(expr, joints=joints)), columns,
                                 " " * (visible_width(head) + CONTINUATION))
        return "\n".join(lines)
    head = latex_to_unicode(chain.lhs) if chain.lhs else ""
    indent = " " * (visible_width(head) + 1)
    lines = wrap_linear(f"{head} = {latex_to_unicode(chain.rhs)}", columns,
                        indent + "  " + " " * CONTINUATION) if chain.rhs else []
    beside_head = not chain.rhs and bool(head)    # the first form goes next to the lhs
    shown_before = lines[0] if lines else ""
    unit = unit_unicode(chain.unit or "")
    # room for the unit after the result; never narrower than half the terminal (a long lhs)
    room = columns - len(indent) - 2 - CONTINUATION - (visible_width(unit) + 1 if unit else 0)
    breaker = FormBreaker(terminal.printer, terminal.namer, max(room, columns // 2), terminal.named)
    for number, form in enumerate(chain.forms, start=1):
        blocks = [rendered(piece) for piece in breaker.lines(form)]
        text = "\n".join("\n".join(block) for block, _ in blocks)
        if text == shown_before:
            continue
        shown_before = text
        if unit and number == len(chain.forms):   # the result's unit beside its last line
            block, baseline = blocks[-1]
            blocks[-1] = ([line + (" " + unit if index == baseline else "")
                           for index, line in enumerate(block)], baseline)
        lines += _placed(blocks, f"{head} = " if beside_head else indent + "= ", indent)
        beside_head = False
    lines += _definitions(breaker, terminal)
    return "\n".join(line.rstrip() for line in lines if line.strip() or not line)


@dataclass(frozen=True)
class _Shown:
    """A block as a template sees it."""

    kind: str
    text: Any = ""
    rows: tuple[str, ...] = ()
    math: Any = ""


def _convert(block: Block, fmt: str, terminal: _Terminal | None = None) -> _Shown | None:
    rows = block.chain.rows if block.chain else ()
    if fmt == "html":
        if block.kind in ("equation", "definitions"):
            return _Shown(block.kind, Markup(html_text(block.text, inline_mathml, trusted=True)),
                          rows, Markup(rows_mathml(rows)))
        return _Shown(block.kind, Markup(html_text(block.text, inline_mathml,
                                                   trusted=block.kind != "text")))
    if fmt == "text":
        if block.kind == "definitions":
            return None      # the terminal names the entries of what does not fit its width
        if block.kind == "equation":
            return _Shown(block.kind, "", rows, _text_chain(block.chain, terminal))
        return _Shown(block.kind, wrap_prose(plain_text(block.text), terminal.columns))
    escape = tex_text if fmt == "tex" else md_text
    text = escape(block.text, trusted=block.kind != "text")
    if block.kind == "text" and fmt == "md" and text.strip():
        text = f"*{text.strip()}*"
    return _Shown(block.kind, text, rows)


def _statement(text: str, fmt: str, by_label: dict[str, int]) -> Any:
    text = with_figure_numbers(text, by_label)
    if not text.strip():
        return ""
    if fmt == "md":
        paragraphs = [p.strip() for p in text.strip().split("\n\n") if p.strip()]
        return "\n\n".join(f"*{md_text(p)}*" for p in paragraphs)
    return untrusted_text(text.strip(), fmt)


def _heading(exercise, lang: str, word_key: str) -> str:
    words = catalog(lang).document
    number = exercise.number if exercise.number is not None else exercise.id
    return f"{words[word_key]} {number}"


def _exercise_context(solution, fmt: str, lang: str, *, with_solutions: bool,
                      figure: dict | None, by_label: dict[str, int]) -> dict[str, Any]:
    exercise = solution.exercise
    heading = _heading(exercise, lang, "exercise")
    title = one_line(exercise.title.get(lang).strip())
    if title:
        heading = f"{heading}. {title}"
    terminal = None
    if fmt == "text":
        terminal = _Terminal(exercise_joints(exercise), text_columns(), entry_namer(exercise),
                             catalog(lang).document.get("where", ""))
    blocks = []
    if with_solutions:
        for block in solution_blocks(solution, lang, broken=fmt != "text"):
            shown = _convert(block, fmt, terminal)
            if shown is not None:
                blocks.append(shown)
    return {
        "heading": untrusted_text(heading, fmt),
        "plain_heading": heading,
        "anchor": "ex-" + "".join(ch if ch.isalnum() else "-" for ch in str(exercise.id)),
        "statement": _statement(statement_with_values(exercise.statement.get(lang),
                                                      getattr(exercise, "variants", None), lang),
                                fmt, by_label),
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
    numbers = figure_numbers([solution])
    number = numbers.by_exercise[0]
    if fmt == "html":
        figure = html_figure(solution, lang, number)
    else:
        figure = text_figure(solution, lang, number) if fmt == "text" else None
    context = _exercise_context(solution, fmt, lang, with_solutions=True, figure=figure,
                                by_label=numbers.by_label)
    return _template(fmt, "exercise").render(context)


# -- documents --------------------------------------------------------------------------------
def _document_text(solutions, fmt: str, lang: str, title: str | None, with_solutions: bool,
                   figure_for, numbers: FigureNumbers) -> str:
    words = catalog(lang).document
    if title is None:
        title = words["default_title"] if with_solutions else words["problem_sheet_title"]
    title = one_line(title)
    contexts = [_exercise_context(s, fmt, lang, with_solutions=with_solutions,
                                  figure=figure_for(s, number), by_label=numbers.by_label)
                for s, number in zip(solutions, numbers.by_exercise)]
    exercise_template = _template(fmt, "exercise")
    exercises = [exercise_template.render(c) for c in contexts]
    if fmt == "html":
        exercises = [Markup(e) for e in exercises]
    return _template(fmt, "document").render(
        title=untrusted_text(title, fmt), contents=words["contents"], babel=words["babel"],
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
    numbers = figure_numbers(solutions)        # checks the set's figure labels first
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
    if fmt == "html":
        figure_for = lambda s, number: html_figure(s, lang, number)
    elif fmt == "text":
        figure_for = lambda s, number: text_figure(s, lang, number)
    elif out is None:      # md and tex as a string: no figure files, the references still hold
        figure_for = lambda s, number: None
    else:
        used: set[str] = set()
        folder, stem = Path(out).parent, Path(out).stem
        figure_for = lambda s, number: file_figure(s, lang, number, folder, stem, fmt, protect, used)
    text = _document_text(solutions, fmt, lang, title, with_solutions, figure_for, numbers)
    if out is None:
        return text
    out = Path(out)
    return write_atomic(out, text, protect=protect)
