"""A document's figures: each exercise's picture with its numbered caption, per format.

In: a Solution, the language, the figure's number in its document (:mod:`.figure_refs`).
Out: the dict the templates show (``number``, ``word``, ``text`` safe for the format,
``plain`` for alt text; ``src`` for html/md/tex, ``line`` for the terminal), or None when
the exercise has no figure. md and tex figures are files written next to the document.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from robodyn.solvers.output_files import bounded_name, write_atomic
from robodyn.templates.inline import one_line, plain_text
from robodyn.templates.blocks import catalog
from robodyn.templates.text_wrap import text_columns, wrap_prose
from robodyn.templates.untrusted_text import untrusted_text

__all__ = ["caption", "text_figure", "html_figure", "file_figure"]


def caption(solution, lang: str, fmt: str, number: int) -> dict[str, Any]:
    """The caption's number and text: the file's ``figure.caption`` or one naming what is
    drawn (a robot's DH convention); ``text`` is safe for ``fmt``, ``plain`` is for alt text."""
    words = catalog(lang).document
    exercise = solution.exercise
    named = exercise.figure.caption if exercise.figure is not None else None
    if exercise.kind == "robot":      # a robot's caption always names its DH convention
        problem = exercise.problem
        convention = words[f"convention_{problem.robot.convention}"]
        if named is not None:
            text = named.get(lang).strip() + " " + words["robot_convention"]
        else:
            text = words["robot_figure_state" if problem.state is not None else "robot_figure"]
        text = text.replace("<<convention>>", convention)
    else:
        text = named.get(lang).strip() if named is not None else words["body_figure"]
    return {"number": number, "word": words["figure"], "text": untrusted_text(one_line(text), fmt),
            "plain": f"{words['figure']} {number}. {plain_text(one_line(text))}"}


def text_figure(solution, lang: str, number: int | None) -> dict | None:
    """The terminal shows no picture, only the caption (so that a reference has its figure)."""
    if number is None:
        return None
    shown = caption(solution, lang, "plain", number)   # wrapped as one line, brackets included
    return {**shown, "line": wrap_prose(f"[{shown['word']} {number}. {shown['text']}]", text_columns())}


def html_figure(solution, lang: str, number: int | None) -> dict | None:
    """The figure embedded in the page (an SVG data URI) with its caption."""
    if number is None:
        return None
    from robodyn.templates import figures   # numpy and matplotlib: only for a figure
    svg = figures.figure_svg(solution)
    if svg is None:
        return None
    return {"src": figures.data_uri(svg, "image/svg+xml"), **caption(solution, lang, "html", number)}


def file_figure(solution, lang: str, number: int | None, folder: Path, stem: str, fmt: str,
                 protect: set[Path], used: set[str]) -> dict | None:
    """Write the figure next to the document; ``src`` is relative to it.

    ``used``: the names already written for this document; two ids with one safe name
    (``cone.a``, ``cone-a``) get ``-2``, ``-3``... so each exercise shows its own figure."""
    if number is None:
        return None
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
    return {"src": name, **caption(solution, lang, fmt, number)}
