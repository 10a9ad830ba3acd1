"""solve_robot: ``want`` as flags, each section made (or not) where it is made."""

import sympy as sp

from robodyn.solvers.robots import solve_robot
from robodyn.solvers.robots.simplify import vanishes
from robodyn.solvers.robots.solver import Wanted
from support.unit05_robots import (L1, L3, c, e10_robot, e11_robot, exercise, g, l3, m1, m2, m3,
                                   s, t2)


def _keys(solution):
    return [step.key for step in solution.steps]


def test_wanted_reads_the_six_sections_of_want():
    wanted = Wanted.of(("energies", "skew_symmetry"))
    assert (wanted.kinematics, wanted.jacobians, wanted.energies, wanted.dynamics,
            wanted.matrices, wanted.skew_symmetry) == (False, False, True, False, False, True)
    assert wanted.tau and not Wanted.of(("kinematics", "energies")).tau


def test_energies_alone_give_the_energies_and_their_steps_only():
    solution = solve_robot(exercise(e10_robot(), "newton-euler", want=("energies",)))
    assert sorted(solution.results) == ["kinetic_energy", "lagrangian", "potential_energy"]
    keys = _keys(solution)
    assert keys[0] == "section.el.kinetic" and keys[-1] == "el.lagrangian"
    assert "section.el.equations" not in keys and not any(k.startswith("ne.") for k in keys)
    # U = -sum m_i p_Ci . g with g = (-g, 0, 0): heights along x0 (the slider moves along z0).
    U = g * ((m1 + m2 + m3) * L1 + m3 * (L3 + l3) * s(t2))
    assert vanishes(solution.results["potential_energy"] - U)


def test_jacobians_without_kinematics_skip_the_transforms():
    solution = solve_robot(exercise(e10_robot(), "newton-euler", want=("jacobians",)))
    keys = _keys(solution)
    assert keys[0] == "section.robot.jacobians"
    assert not any(k.startswith(("kin.dh", "kin.link", "kin.compose")) for k in keys)
    assert sorted(solution.results) == ["Jv", "Jw", "Jw_link"]
    assert solution.results["Jw"]["1"] == sp.zeros(3, 3)   # joint 1 slides


def test_skew_symmetry_alone_shows_the_proof_after_the_dynamics():
    solution = solve_robot(exercise(e10_robot(), "newton-euler", want=("skew_symmetry",)))
    keys = _keys(solution)
    start = keys.index("section.fact")
    assert keys[start:] == ["section.fact", "fact.Mdot", "fact.Mdot_minus_2C", "fact.skew.holds"]
    assert keys[0] == "section.ne.outward"
    assert solution.results["skew_symmetric"] is True and solution.results["methods_agree"] is True
    assert "M" not in solution.results and "tau" not in solution.results
    # Mdot_12 of the PRR arm: d/dt of M_12 = -m3 (L3 + l3) sin(theta2).
    t2_dot = e10_robot().qd[1]
    assert vanishes(solution.results["Mdot"][0, 1] + m3 * (L3 + l3) * c(t2) * t2_dot)


def test_euler_lagrange_tau_and_matrices_with_both_methods():
    solution = solve_robot(exercise(e11_robot(), "both", want=("dynamics", "matrices")))
    keys = _keys(solution)
    assert keys.index("section.ne.outward") < keys.index("section.el.kinetic") \
        < keys.index("section.el.equations") < keys.index("section.fact")
    assert solution.results["methods_agree"] is True
    M = solution.results["M"]
    assert all(vanishes(M[i, j] - M[j, i]) for i in range(4) for j in range(4))
