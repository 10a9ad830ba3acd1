"""Composite bodies and attitudes against oracles that share none of robodyn's code.

- Pinocchio: each part is a ``pin.Inertia(mass, lever, I_own)`` (the part's tensor about its
  own centre, by the handbook formulas written here), placed by ``pin.SE3(A, position).act``,
  and the parts are added (a removed part is subtracted through the dynamic parameters,
  which is what Inertia addition is: a sum of (m, m c, I_origin)); the total's mass, lever
  and tensor are compared with robodyn's composite, at its centre and in a frame.
- Hand closed forms: a hollow cylinder, a tube as a cylinder minus a cylinder, an L-section.
- Attitudes: ``rpy`` against ``pin.rpy.rpyToMatrix``, ZYX, ZYZ and axis-angle against
  ``pin.utils.rotate`` products and ``pin.exp3``.
"""

import math
import textwrap

import numpy as np
import pinocchio as pin
import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solve import solve

TOL = 1e-9


def solved(tmp_path, text, name="body.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    solution = solve(load_exercise(path))
    return solution, {s.name: s for s in solution.exercise.symbols.values()}


def numbers(matrix):
    return np.array(sp.Matrix(matrix).evalf(), dtype=float)


# --- handbook tensors about the centre, own axes (not robodyn's integrals) -------------------
def cuboid(m, x, y, z):
    return np.diag([m * (y * y + z * z), m * (x * x + z * z), m * (x * x + y * y)]) / 12


def cylinder(m, r, h):
    return np.diag([m * (3 * r * r + h * h) / 12, m * (3 * r * r + h * h) / 12, m * r * r / 2])


def rod(m, length):                    # slender, along its own z
    return np.diag([m * length ** 2 / 12, m * length ** 2 / 12, 0.0])


def placed(mass, inertia_own, A, position):
    return pin.SE3(np.asarray(A, dtype=float), np.asarray(position, dtype=float)).act(
        pin.Inertia(mass, np.zeros(3), inertia_own))


def total_of(parts):
    """Sum of (sign, pin.Inertia): the dynamic parameters are linear in the parts."""
    params = sum(sign * inertia.toDynamicParameters() for sign, inertia in parts)
    return pin.Inertia.FromDynamicParameters(params)


PLATE = """\
id: plate
kind: body
statement: s
body:
  shape: composite
  parts:
    - {name: plate, shape: cuboid, dimensions: {x: a, y: b, z: t}, density: rho, position: [0, 0, 0]}
    - {name: bore, shape: cylinder, dimensions: {radius: r, height: t}, density: rho,
       position: [a/4, 0, 0], remove: true}
    - {name: tip, shape: point, mass: m_t, position: [a/2, 0, 0]}
    - {name: arm, shape: rod, dimensions: {length: L}, mass: m_r, position: [0, b/2 + L/2, 0],
       rpy: [90 deg, 0, 0]}
    - {name: boss, shape: cylinder, dimensions: {radius: r, height: 2*t}, density: rho,
       position: [-a/4, b/8, t], euler_zyz: [30 deg, 45 deg, 60 deg]}
frames:
  "1": {origin: [a/2, 0, 0], rpy: [0, 0, 90 deg]}
  "2": {origin: [-a/3, b/5, t/2], rpy: [30 deg, -45 deg, 60 deg]}
values: {a: 0.2, b: 0.08, t: 0.01, r: 0.02, rho: 2700, m_t: 0.5, m_r: 0.2, L: 0.1}
"""


def plate_oracle():
    a, b, t, r, rho, m_t, m_r, L = 0.2, 0.08, 0.01, 0.02, 2700.0, 0.5, 0.2, 0.1
    m_plate, m_bore, m_boss = rho * a * b * t, rho * math.pi * r * r * t, rho * math.pi * r * r * 2 * t
    zyz = (pin.utils.rotate("z", math.radians(30)) @ pin.utils.rotate("y", math.radians(45))
           @ pin.utils.rotate("z", math.radians(60)))
    return total_of([
        (1, placed(m_plate, cuboid(m_plate, a, b, t), np.eye(3), [0, 0, 0])),
        (-1, placed(m_bore, cylinder(m_bore, r, t), np.eye(3), [a / 4, 0, 0])),
        (1, placed(m_t, np.zeros((3, 3)), np.eye(3), [a / 2, 0, 0])),
        (1, placed(m_r, rod(m_r, L), pin.rpy.rpyToMatrix(math.pi / 2, 0, 0), [0, b / 2 + L / 2, 0])),
        (1, placed(m_boss, cylinder(m_boss, r, 2 * t), zyz, [-a / 4, b / 8, t])),
    ])


@pytest.fixture(scope="module")
def plate(tmp_path_factory):
    return solved(tmp_path_factory.mktemp("plate"), PLATE)


def test_composite_mass_centre_and_tensor_match_pinocchio_inertia_addition(plate):
    solution, _ = plate
    total = plate_oracle()
    numeric = solution.numeric
    assert float(numeric["mass"]) == pytest.approx(total.mass, rel=TOL)
    assert np.allclose(numbers(numeric["center_of_mass"]).ravel(), total.lever, atol=TOL)
    assert np.allclose(numbers(numeric["inertia_com"]), total.inertia, atol=1e-12, rtol=TOL)


def test_composite_tensor_in_rotated_frames_matches_pinocchio(plate):
    solution, _ = plate
    total = plate_oracle()
    frames = {"1": ([0.1, 0, 0], pin.rpy.rpyToMatrix(0, 0, math.pi / 2)),
              "2": ([-0.2 / 3, 0.08 / 5, 0.005], pin.rpy.rpyToMatrix(*np.radians([30, -45, 60])))}
    for name, (origin, A) in frames.items():
        in_frame = pin.SE3(A, np.array(origin)).actInv(total)   # the total seen from frame F
        about_origin = in_frame.matrix()[3:, 3:]                  # rotational block: about F's origin
        ours = numbers(solution.numeric["inertia"][name])
        assert np.allclose(ours, about_origin, atol=1e-12, rtol=TOL), name


def test_the_symbolic_composite_agrees_with_its_own_numbers(plate):
    solution, s = plate
    subs = {s[k]: v for k, v in {"a": 0.2, "b": 0.08, "t": 0.01, "r": 0.02, "rho": 2700,
                                 "m_t": 0.5, "m_r": 0.2, "L": 0.1}.items()}
    symbolic = numbers(solution.results["inertia_com"].subs(subs))
    assert np.allclose(symbolic, plate_oracle().inertia, atol=1e-12, rtol=TOL)


def test_hollow_cylinder_closed_form_and_the_tube_primitive(tmp_path):
    # a hollow cylinder, radii a < b: m = rho pi h (b^2 - a^2), I_zz = m (a^2 + b^2) / 2,
    # I_xx = m (3 (a^2 + b^2) + h^2) / 12 (handbook)
    difference, s = solved(tmp_path, """\
        id: hollow
        kind: body
        statement: s
        body:
          shape: composite
          parts:
            - {name: outer, shape: cylinder, dimensions: {radius: b, height: h}, density: rho}
            - {name: hole, shape: cylinder, dimensions: {radius: a, height: h}, density: rho, remove: true}
        """, "hollow.yaml")
    tube, t = solved(tmp_path, """\
        id: tube
        kind: body
        statement: s
        body: {shape: tube, dimensions: {inner_radius: a, outer_radius: b, height: h}, density: rho}
        """, "tube.yaml")
    a, b, h, rho = s["a"], s["b"], s["h"], s["rho"]
    m = rho * sp.pi * h * (b**2 - a**2)
    tensor = difference.results["inertia_com"]
    assert sp.simplify(difference.results["mass"] - m) == 0
    assert sp.simplify(tensor[2, 2] - m * (a**2 + b**2) / 2) == 0
    assert sp.simplify(tensor[0, 0] - m * (3 * (a**2 + b**2) + h**2) / 12) == 0
    same = {t["a"]: a, t["b"]: b, t["h"]: h, t["rho"]: rho}
    assert sp.simplify(sp.Matrix(tube.results["inertia_com"]).subs(same) - tensor) == sp.zeros(3)
    assert sp.simplify(tube.results["mass"].subs(same) - m) == 0


def test_l_section_against_its_hand_closed_form(tmp_path):
    # Two blocks of depth w (along z): foot [0, a] x [0, t], web [0, t] x [t, b] (x, y).
    # m1 = rho a t w, m2 = rho t (b - t) w, M = m1 + m2.
    # x_C = (m1 a/2 + m2 t/2) / M, y_C = (m1 t/2 + m2 (b + t)/2) / M, z_C = 0.
    # About the corner (origin), axes x, y, z, a block [x0, x1] x [y0, y1] x [-w/2, w/2] has
    #   I_zz = m (x0^2 + x0 x1 + x1^2)/3 + m (y0^2 + y0 y1 + y1^2)/3
    #   I_xy = -m (x0 + x1)(y0 + y1)/4,
    # and at the centre (Steiner back) I^C_zz = I_zz^O - M (x_C^2 + y_C^2), I^C_xy = I_xy^O + M x_C y_C.
    solution, s = solved(tmp_path, """\
        id: l
        kind: body
        statement: s
        body:
          shape: composite
          parts:
            - {name: foot, shape: cuboid, dimensions: {x: a, y: t, z: w}, density: rho, position: [a/2, t/2, 0]}
            - {name: web, shape: cuboid, dimensions: {x: t, y: b - t, z: w}, density: rho,
               position: [t/2, t + (b - t)/2, 0]}
        """)
    a, b, t, w, rho = (s[k] for k in ("a", "b", "t", "w", "rho"))
    m1, m2 = rho * a * t * w, rho * t * (b - t) * w
    M = m1 + m2
    xc, yc = (m1 * a / 2 + m2 * t / 2) / M, (m1 * t / 2 + m2 * (b + t) / 2) / M

    def izz(m, x0, x1, y0, y1):
        return m * (x0**2 + x0 * x1 + x1**2) / 3 + m * (y0**2 + y0 * y1 + y1**2) / 3

    def ixy(m, x0, x1, y0, y1):
        return -m * (x0 + x1) * (y0 + y1) / 4

    izz_o = izz(m1, 0, a, 0, t) + izz(m2, 0, t, t, b)
    ixy_o = ixy(m1, 0, a, 0, t) + ixy(m2, 0, t, t, b)
    tensor = solution.results["inertia_com"]
    com = solution.results["center_of_mass"]
    assert sp.simplify(com[0] - xc) == 0 and sp.simplify(com[1] - yc) == 0 and com[2] == 0
    assert sp.simplify(tensor[2, 2] - (izz_o - M * (xc**2 + yc**2))) == 0
    assert sp.simplify(tensor[0, 1] - (ixy_o + M * xc * yc)) == 0


ATTITUDES = [
    ("rpy: [0.3, -0.7, 1.1]", pin.rpy.rpyToMatrix(0.3, -0.7, 1.1)),
    ("rpy: [10 deg, 20deg, 30 deg]", pin.rpy.rpyToMatrix(*np.radians([10, 20, 30]))),
    ("euler_zyx: [1.1, -0.7, 0.3]", pin.rpy.rpyToMatrix(0.3, -0.7, 1.1)),
    ("euler_zyz: [0.4, 1.2, -0.5]",
     pin.utils.rotate("z", 0.4) @ pin.utils.rotate("y", 1.2) @ pin.utils.rotate("z", -0.5)),
    ("axis_angle: {axis: [1, 2, 2], angle: 50 deg}",
     pin.exp3(np.array([1.0, 2.0, 2.0]) / 3 * math.radians(50))),
]


@pytest.mark.parametrize("orientation,attitude", ATTITUDES, ids=[a[0].split(":")[0] for a in ATTITUDES])
def test_frame_attitudes_against_pinocchio(tmp_path, orientation, attitude):
    # a frame given by angles has R_C^F = A^T
    solution, _ = solved(tmp_path, f"""\
        id: f
        kind: body
        statement: s
        body: {{shape: cuboid, dimensions: {{x: 1, y: 2, z: 3}}, mass: 6}}
        frames:
          F: {{origin: [0, 0, 0], {orientation}}}
        """)
    R = numbers(solution.exercise.problem.frames[0].R)
    assert np.allclose(R, np.asarray(attitude).T, atol=1e-12)
    box = np.diag([6 * (4 + 9), 6 * (1 + 9), 6 * (1 + 4)]) / 12
    assert np.allclose(numbers(solution.results["inertia"]["F"]), R @ box @ R.T, atol=1e-12)


def test_textbook_angles_are_exact(tmp_path):
    solution, _ = solved(tmp_path, """\
        id: f
        kind: body
        statement: s
        body: {shape: point, mass: m}
        frames:
          "1": {origin: [0, 0, 0], rpy: [0, 0, 30 deg]}
          "2": {origin: [0, 0, 0], rpy: [0, 0, 90 deg]}
          "3": {origin: [0, 0, 0], R: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]}
        """)
    frames = {f.name: f.R for f in solution.exercise.problem.frames}
    assert frames["1"][0, 0] == sp.sqrt(3) / 2 and frames["1"][0, 1] == sp.Rational(1, 2)
    assert frames["2"] == frames["3"]
