"""Figures: a body drawn to scale with its dimensions and frames; a robot at its state (the
zero configuration when none is given) with its joints, links and DH frames.

In: a Solution; the geometry comes from :mod:`robodyn.solvers.figure_geometry` (numbers from
the exercise's ``values``), the drawing from :mod:`.drawing`. Out: SVG or vector PDF bytes
(matplotlib, Agg, deterministic: no dates, fixed ids), or None when there is nothing to draw
(concept exercises).
"""

from __future__ import annotations

import base64
import io

import sympy as sp

from robodyn.solvers.exercise.figure_labels import has_figure as exercise_has_figure
from robodyn.solvers.figure_geometry import figure_scene
from robodyn.templates.figures.drawing import draw_scene
from robodyn.templates.figures.mathtext_cache import share_parses

__all__ = ["figure_svg", "figure_pdf", "data_uri", "has_figure", "draw_figure"]

# text as outlines (svg) and Type 3 glyphs (pdf): vector, and the same on every machine
_STYLE = {"svg.hashsalt": "robodyn", "svg.fonttype": "path", "pdf.fonttype": 3,
          "mathtext.fontset": "cm", "font.family": "DejaVu Sans"}


def has_figure(solution) -> bool:
    """Whether the exercise has a figure (body and robot exercises do)."""
    return exercise_has_figure(solution.exercise)


def _dimension_text(expr) -> tuple[str, bool]:
    """A dimension's label: the expression as mathtext (robodyn writes it), else as text."""
    from matplotlib.mathtext import MathTextParser
    from robodyn.templates.notation import latex
    share_parses()
    text = "$%s$" % latex(expr)
    try:
        MathTextParser("path").parse(text)
    except ValueError:
        return sp.sstr(expr), False
    return text, True


def draw_figure(solution):
    """The matplotlib Figure of the exercise (closed by the caller), or None."""
    scene = figure_scene(solution)
    if scene is None:
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    share_parses()
    with matplotlib.rc_context(_STYLE):
        figure = plt.figure()
        draw_scene(figure, scene, _dimension_text)
    return figure


def _saved(solution, fmt: str, metadata: dict) -> bytes | None:
    import matplotlib
    figure = draw_figure(solution)
    if figure is None:
        return None
    import matplotlib.pyplot as plt
    buffer = io.BytesIO()
    with matplotlib.rc_context(_STYLE):
        figure.savefig(buffer, format=fmt, metadata=metadata)
    plt.close(figure)
    return buffer.getvalue()


def figure_svg(solution) -> bytes | None:
    """The exercise's figure as SVG bytes, or None."""
    return _saved(solution, "svg", {"Date": None, "Creator": None})


def figure_pdf(solution) -> bytes | None:
    """The exercise's figure as vector PDF bytes (for \\includegraphics), or None."""
    return _saved(solution, "pdf", {"CreationDate": None, "Creator": None, "Producer": None})


def data_uri(data: bytes, mime: str) -> str:
    """``data:<mime>;base64,...`` for embedding in HTML."""
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"
