"""Figure numbers of a document and the ``{fig:label}`` references of its statements.

Figures are numbered 1, 2, ... in the order the exercises are shown, one per exercise that
has a figure; a label (``figure: {label: robot}``) names its exercise's number, and
``{fig:robot}`` in any statement of the set becomes that number in every format and language
(LaTeX's own counter is set to the same number, so the PDF's caption and text agree). Any
other ``{...}`` of a statement is left as it is.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from robodyn.solvers.exercise.figure_labels import REFERENCE, check_figure_labels, has_figure

__all__ = ["FigureNumbers", "figure_numbers", "with_figure_numbers"]


@dataclass(frozen=True)
class FigureNumbers:
    """``by_exercise``: the figure number of each exercise shown (None: no figure);
    ``by_label``: label -> number."""

    by_exercise: tuple[int | None, ...]
    by_label: dict[str, int]


def figure_numbers(solutions: Sequence) -> FigureNumbers:
    """Number the figures of ``solutions`` (in order); a label given twice or a reference to
    no figure of the set is a located ExerciseError."""
    check_figure_labels(s.exercise for s in solutions)
    numbers, labels, count = [], {}, 0
    for solution in solutions:
        if not has_figure(solution.exercise):
            numbers.append(None)
            continue
        count += 1
        numbers.append(count)
        if solution.exercise.figure is not None:
            labels[solution.exercise.figure.label] = count
    return FigureNumbers(tuple(numbers), labels)


def with_figure_numbers(text: str, by_label: dict[str, int]) -> str:
    """``text`` with each ``{fig:label}`` replaced by the label's figure number."""
    return REFERENCE.sub(lambda match: str(by_label[match.group(1)]), text)
