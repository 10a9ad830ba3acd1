"""A student's key is the symbolic solution, solved once, evaluated at their numbers: it
equals solving the student's exercise directly, and the textbook closed forms."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from robodyn.solvers.exercise.loader import load_exercise
from robodyn.solvers.solution_cache import cached_solve
from robodyn.solvers.solve import solve
from robodyn.solvers.variants.apply import apply_variant
from robodyn.solvers.variants.draw import draw_values
from robodyn.solvers.variants.physical import base_subs
from robodyn.solvers.variants.solution import prepare, variant_solution

ROOT = Path(__file__).resolve().parents[2]
VARIANTS = ROOT / "exercises" / "variants"


def student_exercise(path: Path, student: str):
    exercise = load_exercise(path)
    drawn = draw_values(exercise.variants, "robotica-2026", exercise.id, student, exercise.symbols,
                        base_subs(exercise.problem))
    return exercise, apply_variant(exercise, drawn), drawn


def numbers(value) -> list[float]:
    """Every number of a numeric result, flattened in order (a dict by its sorted keys)."""
    if isinstance(value, dict):
        return [x for k in sorted(value) for x in numbers(value[k])]
    if isinstance(value, sp.MatrixBase):
        return [float(x) for x in value]
    if isinstance(value, (bool, sp.logic.boolalg.BooleanAtom)):
        return [float(bool(value))]
    return [float(value)]


@pytest.mark.parametrize("name", ["u05-e09-variants.yaml", "u05-e10-variants.yaml"])
@pytest.mark.parametrize("student", ["A2617"])
def test_reusing_the_symbolic_solution_equals_solving_the_variant(name, student):
    exercise, variant, _ = student_exercise(VARIANTS / name, student)
    reused = variant_solution(cached_solve(exercise), variant)
    direct = solve(variant)
    assert reused.results == direct.results
    assert set(reused.numeric) == set(direct.numeric)
    for key in direct.numeric:
        assert numbers(reused.numeric[key]) == pytest.approx(numbers(direct.numeric[key]), rel=1e-12)
    assert [s.key for s in reused.steps] == [s.key for s in direct.steps]
    numeric_steps = [s for s in direct.steps if "numeric" in s.key]
    assert numeric_steps and [s.data for s in reused.steps if "numeric" in s.key] == [s.data for s in numeric_steps]
    # the class path: the exercise prepared once (state and unvaried values put in) gives the same numbers
    symbolic = cached_solve(exercise)
    prepared = variant_solution(symbolic, variant, prepare(symbolic, exercise))
    for key in direct.numeric:
        assert numbers(prepared.numeric[key]) == numbers(reused.numeric[key])


def test_the_cone_key_is_the_textbook_closed_form_at_the_students_numbers():
    # solid cone, base at the origin: m = rho pi R^2 h / 3; about the base, I_zz = 3 m R^2 / 10 and
    # I_xx = m (3 R^2 / 20 + h^2 / 10); the key is in g and g mm^2 (units: of the file)
    exercise, variant, drawn = student_exercise(VARIANTS / "u05-e09-variants.yaml", "A2601")
    R, h, rho = (float(drawn[k].si) for k in ("R", "h", "rho"))
    mass = rho * 3.141592653589793 * R**2 * h / 3
    numeric = variant_solution(cached_solve(exercise), variant).numeric
    assert float(numeric["mass"]) == pytest.approx(mass * 1e3, rel=1e-12)
    tensor = numeric["inertia"]["1"]
    assert float(tensor[2, 2]) == pytest.approx(0.3 * mass * R**2 * 1e9, rel=1e-12)
    assert float(tensor[0, 0]) == pytest.approx(mass * (3 * R**2 / 20 + h**2 / 10) * 1e9, rel=1e-12)


def test_the_prr_key_is_the_symbolic_tau_at_the_students_numbers():
    exercise, variant, drawn = student_exercise(VARIANTS / "u05-e10-variants.yaml", "A2605")
    symbolic = cached_solve(exercise)
    numeric = variant_solution(symbolic, variant).numeric
    problem = variant.problem
    subs = dict(problem.values)
    robot = problem.robot
    for symbols, state in ((robot.q, problem.state.q), (robot.qd, problem.state.qd), (robot.qdd, problem.state.qdd)):
        subs.update(zip(symbols, state))
    by_name = {s.name: v for s, v in subs.items()}
    tau = symbolic.results["tau"]
    expected = [float(e.subs({s: by_name[s.name] for s in e.free_symbols})) for e in tau]
    assert [float(x) for x in numeric["tau"]] == pytest.approx(expected, rel=1e-12)
    # and the student's own m3 is the one used: another m3 gives another tau
    assert by_name["m3"] == drawn["m3"].si


def test_a_plain_solve_of_a_variant_exercise_keeps_the_files_values():
    exercise = load_exercise(VARIANTS / "u05-e09-variants.yaml")
    numeric = cached_solve(exercise).numeric
    # R = h = 100 mm, aluminium: the seed's m = 2827.43 g
    assert float(numeric["mass"]) == pytest.approx(2827.43, abs=0.005)
