"""Figures are drawn from the solution's data: the body's outline and frames, the robot's
frames; a frame's name is text (never mathtext), and a concept exercise has no figure."""

from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve
from robodyn.templates import figures

UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


def _labels(figure):
    return sorted(text.get_text() for ax in figure.axes for text in ax.texts)


@pytest.fixture(scope="module")
def prism():
    return solve(load_exercise(UNIT / "u05-e08.yaml"))


def test_a_body_is_drawn_with_its_centre_of_mass_and_every_frame(prism):
    figure = figures._figure(prism)
    frames = [frame.name for frame in prism.exercise.problem.frames]
    assert _labels(figure) == sorted(["{C}", *(f"{{{name}}}" for name in frames)])
    # a cuboid's outline is its 12 edges
    ax = figure.axes[0]
    assert len([line for line in ax.lines if len(line.get_xdata()) == 2]) >= 12


def test_a_robot_is_drawn_with_a_frame_per_link_and_the_base():
    solution = solve(load_exercise(UNIT / "u05-e10.yaml"))
    figure = figures._figure(solution)
    names = {label.strip("{}") for label in _labels(figure)}
    assert names == {"0", *map(str, solution.results["T0"])}


def test_frame_names_are_plain_text_not_mathtext(prism):
    figure = figures._figure(prism)
    assert all(text.get_parse_math() is False for text in figure.axes[0].texts)


def test_figures_are_reproducible_bytes_and_concepts_have_none(prism):
    first, second = figures.figure_svg(prism), figures.figure_svg(prism)
    assert first.startswith(b"<?xml") and first == second
    assert figures.figure_pdf(prism).startswith(b"%PDF")
    assert figures.figure_svg(solve(load_exercise(UNIT / "u05-e03.yaml"))) is None
    assert figures.data_uri(b"ab", "image/png") == "data:image/png;base64,YWI="
