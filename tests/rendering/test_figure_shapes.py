"""Every shape of the contract is drawn from its geometry: primitives to scale, custom regions
from their bounds (cartesian, cylindrical, spherical), composites with each part in its pose,
a removed part dashed and point masses as dots; their labels never overlap."""

import itertools

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from robodyn.solvers.exercise.loader import load_exercise  # noqa: E402
from robodyn.solvers.figure_geometry import figure_scene  # noqa: E402
from robodyn.solvers.solve import solve  # noqa: E402
from robodyn.templates import figures  # noqa: E402

_FILE = "id: s\nkind: body\nstatement: s\nwant: [mass, center_of_mass]\nbody: {body}\n{values}"

SHAPES = {
    # shape: (body, values, the drawn extent along x, y, z)
    "tube": ("{shape: tube, dimensions: {inner_radius: r, outer_radius: R, height: h}, mass: m}",
             "values: {r: 2 cm, R: 5 cm, h: 12 cm}", (0.10, 0.10, 0.12)),
    "sphere": ("{shape: sphere, dimensions: {radius: R}, mass: m}", "values: {R: 3 cm}",
               (0.06, 0.06, 0.06)),
    "cylinder": ("{shape: cylinder, dimensions: {radius: R, height: h}, mass: m}",
                 "values: {R: 1 m, h: 4 m}", (2.0, 2.0, 4.0)),
    "rod": ("{shape: rod, dimensions: {length: L}, mass: m}", "values: {L: 2 m}", (0.0, 0.0, 2.0)),
    "box region": ("{shape: custom, density: rho, mass: m, region: {coordinates: cartesian,"
                   " bounds: {x: [0, a], y: [0, b], z: [0, c]}}}", "values: {a: 3 m, b: 2 m, c: 1 m}",
                   (3.0, 2.0, 1.0)),
    "cone region": ("{shape: custom, density: rho, mass: m, region: {coordinates: cylindrical,"
                    " bounds: {r: [0, R*(1 - z/h)], phi: [0, 2*pi], z: [0, h]}}}",
                    "values: {R: 1 m, h: 3 m}", (2.0, 2.0, 3.0)),
    "quarter ball": ("{shape: custom, density: rho, mass: m, region: {coordinates: spherical,"
                     " bounds: {r: [0, R], theta: [0, pi/2], phi: [0, pi/2]}}}", "values: {R: 1 m}",
                     (1.0, 1.0, 1.0)),
}


class _Unsolved:
    """The figure of an exercise not solved ({C} then at the origin): solving a composite
    takes seconds, its figure needs only the file."""

    def __init__(self, exercise):
        self.exercise, self.results = exercise, {}


def _solution(tmp_path, body, values, solved=True):
    path = tmp_path / "s.yaml"
    path.write_text(_FILE.format(body=body, values=values), encoding="utf-8")
    exercise = load_exercise(path)
    return solve(exercise) if solved else _Unsolved(exercise)


def _labels_apart(solution):
    figure = figures.draw_figure(solution)
    renderer = figure.canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for ax in figure.axes for t in ax.texts]
    texts = [t.get_text() for ax in figure.axes for t in ax.texts]
    plt.close(figure)
    for a, b in itertools.combinations(boxes, 2):
        assert min(a.x1, b.x1) - max(a.x0, b.x0) <= 0.5 or min(a.y1, b.y1) - max(a.y0, b.y0) <= 0.5
    return texts


@pytest.mark.parametrize("name", SHAPES)
def test_each_shape_is_drawn_to_scale_with_its_labels_apart(tmp_path, name):
    body, values, extent = SHAPES[name]
    solution = _solution(tmp_path, body, values)
    scene = figure_scene(solution)
    points = np.vstack([m.reshape(-1, 3) for s in scene.solids for m in s.meshes]
                       + [e.points for s in scene.solids for e in s.edges])
    assert np.ptp(points, axis=0) == pytest.approx(extent, abs=2e-3 * max(extent))
    texts = _labels_apart(solution)
    assert {"{C}", "$x_{C}$", "$y_{C}$", "$z_{C}$"} <= set(texts)


def test_a_region_draws_only_its_boundary_not_its_seams(tmp_path):
    # a full turn in phi: phi = 0 and phi = 2 pi meet inside the body, and r = 0 is its axis
    body, values, _ = SHAPES["cone region"]
    (solid,) = figure_scene(_solution(tmp_path, body, values)).solids
    assert len(solid.meshes) == 2                          # the slanted side and the base
    assert len(solid.edges) == 1                           # the rim of the base


def test_a_composite_places_each_part_dashes_a_hole_and_dots_a_point_mass(tmp_path):
    body = ("{shape: composite, parts: ["
            "{name: plate, shape: cuboid, dimensions: {x: a, y: b, z: t}, density: rho},"
            "{name: bore, shape: cylinder, dimensions: {radius: r, height: t}, density: rho,"
            " position: [a/4, 0, 0], remove: true},"
            "{name: tip, shape: point, mass: mt, position: [a/2, 0, 0]},"
            "{name: arm, shape: rod, dimensions: {length: L}, mass: mr, position: [0, b/2 + L/2, 0],"
            " rpy: [90 deg, 0, 0]}]}")
    solution = _solution(tmp_path, body, "values: {a: 4 m, b: 2 m, t: 0.5 m, r: 0.5 m, L: 3 m}",
                         solved=False)
    scene = figure_scene(solution)
    plate, bore, arm = scene.solids
    assert [plate.removed, bore.removed, arm.removed] == [False, True, False]
    hole = np.vstack([m.reshape(-1, 3) for m in bore.meshes])
    assert (hole.min(axis=0) + hole.max(axis=0)) / 2 == pytest.approx([1, 0, 0])
    (rod,) = arm.edges                                     # the rod turned to lie along y
    assert sorted(rod.points[:, 1]) == pytest.approx([1.0, 4.0]) and np.ptp(rod.points[:, 0]) == 0
    assert [list(p) for p in scene.masses] == [[2.0, 0.0, 0.0]]
    texts = _labels_apart(solution)
    assert {"$a$", "$b$", "$t$", "$r$", "$L$"} <= set(texts)
