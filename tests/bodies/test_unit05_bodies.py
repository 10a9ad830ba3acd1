"""The source's exercises 8 (prism) and 9 (cone), solved from their exercise files."""

import json
from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.serialize import solution_to_data
from robodyn.solvers.solve import solve

UNIT = Path(__file__).resolve().parents[2] / "exercises" / "unidad05"


@pytest.fixture(scope="module")
def prism():
    return solve(load_exercise(UNIT / "u05-e08.yaml"))


@pytest.fixture(scope="module")
def cone():
    return solve(load_exercise(UNIT / "u05-e09.yaml"))


def names(solution):
    return {s.name: s for s in solution.exercise.symbols.values()}


def test_prism_tensor_at_frame_1_has_the_seed_products_of_inertia(prism):
    s = names(prism)
    m, a, b, c = s["m"], s["a"], s["b"], s["c"]
    expected = sp.Matrix([
        [m * (a**2 + c**2) / 3, -m * a * b / 4, -m * b * c / 4],
        [-m * a * b / 4, m * (b**2 + c**2) / 3, -m * a * c / 4],
        [-m * b * c / 4, -m * a * c / 4, m * (a**2 + b**2) / 3],
    ])
    assert sp.simplify(prism.results["inertia"]["1"] - expected) == sp.zeros(3)
    assert sp.simplify(prism.results["inertia_com"] - sp.diag(m * (a**2 + c**2) / 12, m * (b**2 + c**2) / 12,
                                                              m * (a**2 + b**2) / 12)) == sp.zeros(3)


def test_prism_reverse_check_is_a_step_that_agrees(prism):
    inverse = [step for step in prism.steps if step.key == "body.frame.inverse"]
    assert len(inverse) == 1 and inverse[0].data["agrees"] is True
    assert inverse[0].result == prism.results["inertia_com"]
    b, a, c = (names(prism)[n] for n in "bac")
    assert inverse[0].data["p_back"] == sp.ImmutableMatrix([-b / 2, a / 2, c / 2])  # the seed's p_1^0


def test_cone_centre_of_mass_and_tensors_match_the_seed(cone):
    s = names(cone)
    m, R, h = s["m"], s["R"], s["h"]
    assert cone.results["center_of_mass"] == sp.ImmutableMatrix([0, 0, h / 4])
    transverse_c = sp.Rational(3, 20) * m * R**2 + sp.Rational(3, 80) * m * h**2
    assert sp.simplify(cone.results["inertia_com"]
                       - sp.diag(transverse_c, transverse_c, sp.Rational(3, 10) * m * R**2)) == sp.zeros(3)
    transverse_1 = sp.Rational(3, 20) * m * R**2 + sp.Rational(1, 10) * m * h**2
    assert sp.simplify(cone.results["inertia"]["1"]
                       - sp.diag(transverse_1, transverse_1, sp.Rational(3, 10) * m * R**2)) == sp.zeros(3)


def test_cone_mass_is_density_times_volume(cone):
    s = names(cone)
    assert sp.simplify(cone.results["mass"] - s["rho"] * sp.pi * s["R"] ** 2 * s["h"] / 3) == 0


def test_cone_numeric_example_of_the_seed_in_grams_and_millimetres(cone):
    assert float(cone.numeric["mass"]) == pytest.approx(2827.43, abs=0.01)
    tensor = cone.numeric["inertia"]["1"]
    assert [float(tensor[i, i]) for i in range(3)] == pytest.approx([7.0686e6, 7.0686e6, 8.4823e6], rel=1e-4)
    assert all(float(tensor[i, j]) == 0 for i in range(3) for j in range(3) if i != j)
    assert float(cone.numeric["center_of_mass"][2]) == pytest.approx(25.0)


def test_cone_steps_show_the_disc_element_integral(cone):
    z_com = [s for s in cone.steps if s.key == "body.com.integral" and s.labels["axis"] == "z"][0]
    assert len(z_com.forms) == 3
    assert isinstance(z_com.forms[1].args[-1], sp.Integral) or any(
        isinstance(a, sp.Integral) for a in z_com.forms[1].args)
    assert z_com.result == names(cone)["h"] / 4


def test_cone_json_follows_the_contract(cone):
    data = json.loads(json.dumps(solution_to_data(cone)))
    assert data["id"] == "u05-e09" and data["kind"] == "body"
    assert set(data["results"]) >= {"mass", "center_of_mass", "inertia_com", "inertia"}
    s = {name: sp.Symbol(name, positive=True) for name in ("m", "R", "h", "rho")}
    # expressions are sympy syntax: a sympy user reads them back (our own code never does this with
    # untrusted text; this is the contract's promise to users)
    back = sp.Matrix(data["results"]["inertia"]["1"]).subs({sp.Symbol(k): v for k, v in s.items()})
    expected = sp.diag(*(sp.Rational(3, 20) * s["m"] * s["R"] ** 2 + s["m"] * s["h"] ** 2 / 10,) * 2,
                       sp.Rational(3, 10) * s["m"] * s["R"] ** 2)
    assert sp.simplify(back - expected) == sp.zeros(3)
    assert data["numeric"]["mass"] == pytest.approx(2827.43, abs=0.01)
    assert data["numeric"]["inertia"]["1"][2][2] == pytest.approx(8.4823e6, rel=1e-4)
    assert data["results"]["center_of_mass"] == ["0", "0", "h/4"]
