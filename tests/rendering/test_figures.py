"""Figures are checked from their data: the scene's numbers (drawn to scale from ``values``,
unequal symbols drawn unequal), the drawing's artists (every label present, no two label
boxes overlapping, the body filling most of the frame) and the bytes (reproducible, vector)."""

import dataclasses
import functools
import itertools
from pathlib import Path

import matplotlib
import numpy as np
import pytest
import sympy as sp

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from robodyn.solvers.exercise.loader import load_exercise  # noqa: E402
from robodyn.solvers.exercise.model import Quantity  # noqa: E402
from robodyn.solvers.figure_geometry import figure_scene  # noqa: E402
from robodyn.solvers.solve import solve  # noqa: E402
from robodyn.templates import figures  # noqa: E402

ROOT = Path(__file__).resolve().parents[2] / "exercises"
UNIT = ROOT / "unidad05"


@dataclasses.dataclass
class _Unsolved:
    """A robot's figure needs only its exercise (no solving)."""
    exercise: object
    results: dict = dataclasses.field(default_factory=dict)


@functools.lru_cache(maxsize=None)
def _solution(path: Path):
    """A body solved once for the module; a robot's figure needs no solving."""
    exercise = load_exercise(path)
    return solve(exercise) if exercise.kind == "body" else _Unsolved(exercise)


@pytest.fixture(scope="module")
def prism():
    return _solution(UNIT / "u05-e08.yaml")


@pytest.fixture(scope="module")
def cone():
    return _solution(UNIT / "u05-e09.yaml")


def _drawn(solution):
    figure = figures.draw_figure(solution)
    renderer = figure.canvas.get_renderer()
    texts = [t for ax in figure.axes for t in ax.texts]
    return figure, renderer, texts


def _extent(mesh_points):
    points = np.vstack([m.reshape(-1, 3) for m in mesh_points])
    return np.ptp(points, axis=0)


def test_a_symbolic_prism_is_drawn_with_three_unequal_edges(prism):
    # x: b, y: a, z: c with no values: three different lengths, each labelled on its edge
    (solid,) = figure_scene(prism).solids
    edges = _extent(solid.meshes)
    assert len({round(e, 6) for e in edges}) == 3
    labels = {str(d.label): np.linalg.norm(d.end - d.start) for d in figure_scene(prism).dimensions}
    assert labels == pytest.approx({"b": edges[0], "a": edges[1], "c": edges[2]})


def test_the_cone_is_drawn_from_its_values_and_per_student_values_change_it(cone):
    # R = h = 100 mm: 0.2 m across, 0.1 m high
    (solid,) = figure_scene(cone).solids
    assert _extent(solid.meshes) == pytest.approx([0.2, 0.2, 0.1], abs=1e-3)
    # another student's numbers (R = 40 mm, h = 150 mm) are the ones drawn
    problem = cone.exercise.problem
    R, h = (problem.values and sorted(problem.values, key=str))[:2]
    values = dict(problem.values)
    values[R] = Quantity(sp.Integer(40), "mm", sp.Rational(40, 1000))
    values[h] = Quantity(sp.Integer(150), "mm", sp.Rational(150, 1000))
    variant = dataclasses.replace(cone, exercise=dataclasses.replace(
        cone.exercise, problem=dataclasses.replace(problem, values=values)))
    (solid,) = figure_scene(variant).solids
    assert _extent(solid.meshes) == pytest.approx([0.08, 0.08, 0.15], abs=1e-3)


def test_every_frame_is_a_labelled_triad_and_the_dimensions_are_labelled(prism):
    figure, _, texts = _drawn(prism)
    shown = {t.get_text() for t in texts}
    plt.close(figure)
    frames = ["C"] + [f.name for f in prism.exercise.problem.frames]
    expected = {"{%s}" % name for name in frames}
    expected |= {"$%s_{%s}$" % (axis, name) for axis in "xyz" for name in frames}
    expected |= {"$a$", "$b$", "$c$"}
    assert shown == expected


def test_a_frame_name_from_the_file_is_text_never_mathtext(tmp_path):
    path = tmp_path / "odd.yaml"
    path.write_text('id: odd\nkind: body\nstatement: s\n'
                    'body: {shape: sphere, dimensions: {radius: R}, mass: m}\n'
                    'frames: {"$^x": {origin: [R, 0, 0]}}\n', encoding="utf-8")
    figure, renderer, texts = _drawn(solve(load_exercise(path)))
    odd = [t for t in texts if "$^x" in t.get_text()]
    assert len(odd) == 4 and all(t.get_parse_math() is False for t in odd)
    figure.savefig(__import__("io").BytesIO(), format="svg")   # draws without a mathtext error
    plt.close(figure)


CASES = [UNIT / "u05-e08.yaml", UNIT / "u05-e09.yaml", UNIT / "u05-e10.yaml", UNIT / "u05-e11.yaml",
         ROOT / "course" / "c04-hemisphere.yaml", ROOT / "course" / "c06-disc-with-hole.yaml",
         ROOT / "course" / "c10-rrr-standard-tool.yaml", ROOT / "robots" / "puma560.yaml",
         ROOT / "robots" / "panda.yaml"]


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_no_two_labels_overlap_and_all_stay_in_the_frame(path):
    solution = _solution(path)
    figure, renderer, texts = _drawn(solution)
    boxes = [t.get_window_extent(renderer) for t in texts]
    frame = figure.bbox
    plt.close(figure)
    assert len(texts) >= 4 * len(figure_scene(solution).frames)
    for a, b in itertools.combinations(boxes, 2):
        overlap_x = min(a.x1, b.x1) - max(a.x0, b.x0)
        overlap_y = min(a.y1, b.y1) - max(a.y0, b.y0)
        assert overlap_x <= 0.5 or overlap_y <= 0.5, (a, b)
    for box in boxes:
        assert frame.x0 - 0.5 <= box.x0 and box.x1 <= frame.x1 + 0.5
        assert frame.y0 - 0.5 <= box.y0 and box.y1 <= frame.y1 + 0.5


@pytest.mark.parametrize("name", ["u05-e08", "u05-e09"])
def test_the_body_fills_most_of_the_frame_with_no_axes_box(name):
    figure, renderer, _ = _drawn(_solution(UNIT / f"{name}.yaml"))
    (ax,) = figure.axes
    assert not ax.axison                                   # no box, ticks or grid
    faces = next(c for c in ax.collections if type(c).__name__ == "PolyCollection")
    corners = ax.transData.transform(np.vstack([path.vertices for path in faces.get_paths()]))
    width, height = np.ptp(corners, axis=0) / (figure.bbox.width, figure.bbox.height)
    plt.close(figure)
    assert max(width, height) >= 0.6 and min(width, height) >= 0.35


def test_a_robot_has_a_joint_solid_per_link_and_links_through_every_frame():
    # u05-e10 (PRR, modified DH): a box for the prismatic joint, cylinders for the revolute ones
    scene = figure_scene(_Unsolved(load_exercise(UNIT / "u05-e10.yaml")))
    assert [len(s.meshes) for s in scene.solids] == [6, 3, 3]
    assert [f.name for f in scene.frames] == ["0", "1", "2", "3", "e"]
    (path,) = scene.links
    for frame in scene.frames:
        assert np.min(np.linalg.norm(path - frame.origin, axis=1)) < 1e-12


def test_a_robot_with_a_state_is_drawn_there():
    # Spong's elbow arm (standard DH) at q = (30, 60, -90) deg: frame {3} at
    # (c1 (a2 c2 + a3 c23), s1 (a2 c2 + a3 c23), d1 + a2 s2 + a3 s23), the textbook's closed form
    scene = figure_scene(_Unsolved(load_exercise(ROOT / "course" / "c10-rrr-standard-tool.yaml")))
    q1, q2, q3 = np.radians([30, 60, -90])
    d1, a2, a3 = 0.33, 0.25, 0.2
    reach = a2 * np.cos(q2) + a3 * np.cos(q2 + q3)
    expected = [np.cos(q1) * reach, np.sin(q1) * reach, d1 + a2 * np.sin(q2) + a3 * np.sin(q2 + q3)]
    frame3 = next(f for f in scene.frames if f.name == "3")
    assert frame3.origin == pytest.approx(expected, abs=1e-12)
    assert scene.convention == "standard"


def test_figures_are_reproducible_vector_files_and_concepts_have_none(cone):
    first, second = figures.figure_svg(cone), figures.figure_svg(cone)
    assert first.startswith(b"<?xml") and first == second
    pdf = figures.figure_pdf(cone)
    assert pdf.startswith(b"%PDF") and b"/Subtype /Image" not in pdf and pdf == figures.figure_pdf(cone)
    assert figures.figure_svg(solve(load_exercise(UNIT / "u05-e03.yaml"))) is None
    assert figures.data_uri(b"ab", "image/png") == "data:image/png;base64,YWI="
