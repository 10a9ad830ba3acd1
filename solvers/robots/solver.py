"""Solve a robot exercise: kinematics, Jacobians, energies, dynamics, M/C/G, skew-symmetry.

In: an :class:`~robodyn.solvers.exercise.model.Exercise` whose problem is a ``RobotProblem``.
Out: a :class:`~robodyn.solvers.steps.Solution` whose ``results`` hold what ``want`` asks
for (keys of the JSON contract plus extras: ``T``, ``T0``, ``com0``, ``Jv``, ``Jw``,
``Jw_link``, ``kinetic_energy``, ``potential_energy``, ``lagrangian``, ``tau``, ``M``,
``C``, ``G``, ``Mdot``, ``Mdot_minus_2C``, ``skew_symmetric``, ``methods_agree``), frame
dicts keyed "1".."N" and "e"; ``numeric`` the same with ``values`` substituted; ``steps``
in the source document's order; ``notes`` (methods agree, skew-symmetry).
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.robots.euler_lagrange import euler_lagrange
from robodyn.solvers.robots.matrix_form import factorize
from robodyn.solvers.robots.kinematics import forward_kinematics, grouping_symbols, kinematics_steps
from robodyn.solvers.exercise.model import Exercise, RobotProblem
from robodyn.solvers.robots.newton_euler import newton_euler
from robodyn.solvers.robots.simplify import readable, readable_matrix, vanishes
from robodyn.solvers.steps import Note, Solution

__all__ = ["solve_robot", "DETAILED_MAX_JOINTS", "FORMS"]

DETAILED_MAX_JOINTS = 4   # beyond this, steps record results only (no substituted forms)


def _dynamics_wanted(want: set[str]) -> bool:
    return bool(want & {"dynamics", "matrices", "skew_symmetry"})


FORMS = ("auto", "readable", "cse")


def solve_robot(exercise: Exercise, form: str = "auto") -> Solution:
    """Solve ``exercise`` (a robot problem); see the module docstring for what comes out.

    ``form`` chooses how τ, M, C, G are written: ``readable`` (collected, trig-simplified,
    as a teacher writes them), ``cse`` (temporaries, then results: for big robots) or
    ``auto`` (readable up to DETAILED_MAX_JOINTS joints, CSE beyond).
    """
    problem = exercise.problem
    if not isinstance(problem, RobotProblem):
        raise TypeError("solve_robot needs a RobotProblem")
    if form not in FORMS:
        raise ValueError(f"form must be one of {FORMS}")
    robot, want, method = problem.robot, set(problem.want), problem.method
    n = len(robot.links)
    if form == "cse" or (form == "auto" and n > DETAILED_MAX_JOINTS):
        return _solve_cse(exercise, robot, want)
    detailed = n <= DETAILED_MAX_JOINTS
    grouping = grouping_symbols(robot)
    kin = forward_kinematics(robot)
    results, steps, notes = {}, [], []

    if want & {"kinematics", "jacobians"}:
        kin_steps = kinematics_steps(robot, kin, jacobians="jacobians" in want, detailed=detailed)
        if "kinematics" not in want:
            kin_steps = [s for s in kin_steps if not s.key.startswith(("kin.link", "kin.compose",
                                                                       "kin.dh", "kin.done"))
                         and s.key != "section.robot.kinematics"]
        steps += kin_steps
    if "kinematics" in want:
        results["T"] = dict(zip(kin.names, kin.link_T))
        results["T0"] = dict(zip(kin.names, kin.T0))
        results["com0"] = dict(zip(kin.names, kin.com0))
    if "jacobians" in want:
        results["Jv"] = dict(zip(kin.names, kin.Jv))
        results["Jw"] = dict(zip(kin.names, kin.Jw))
        results["Jw_link"] = dict(zip(kin.names, kin.Jw_link))

    dynamics = _dynamics_wanted(want)
    use_ne = method in ("newton-euler", "both") and dynamics
    use_el = method in ("euler-lagrange", "both") and dynamics
    # The other method is computed too (quietly) when cheap, so that methods_agree is known.
    check = detailed and dynamics
    ne = newton_euler(robot, kin, detailed=detailed and use_ne) if use_ne or check else None
    el = (euler_lagrange(robot, kin, detailed=detailed)
          if use_el or check or "energies" in want else None)
    if use_ne:
        steps += ne.steps
    if use_el:
        steps += el.steps
    elif "energies" in want:
        steps += [s for s in el.steps
                  if s.key.startswith(("section.el.kinetic", "section.el.potential",
                                       "el.kinetic", "el.potential", "el.lagrangian"))]
    if "energies" in want and el is not None:
        results["kinetic_energy"] = el.kinetic_energy
        results["potential_energy"] = el.potential_energy
        results["lagrangian"] = el.lagrangian

    if dynamics:
        tau = ne.tau if use_ne else el.tau
        if "dynamics" in want:
            results["tau"] = tau
        if ne is not None and el is not None:
            agree = all(vanishes(a - b) for a, b in zip(ne.tau, el.tau))
            results["methods_agree"] = agree
            notes.append(Note("note.methods_agree" if agree else "note.methods_differ"))
        if want & {"matrices", "skew_symmetry"}:
            fact = factorize(robot, tau, el.M if use_el else None, grouping)
            if "matrices" in want:
                results.update(M=fact.M, C=fact.C, G=fact.G)
                steps += [s for s in fact.steps if s.key in ("section.fact", "fact.model", "fact.M",
                                                             "fact.C", "fact.G")]
            if "skew_symmetry" in want:
                results.update(Mdot=fact.Mdot, Mdot_minus_2C=fact.Mdot_minus_2C,
                               skew_symmetric=fact.skew_symmetric)
                if "matrices" not in want:
                    steps.append(fact.steps[0])
                steps += [s for s in fact.steps if s.key.startswith(("fact.Mdot", "fact.skew"))]
                notes.append(Note("note.skew_symmetric" if fact.skew_symmetric
                                  else "note.not_skew_symmetric"))

    numeric = _numeric(results, problem.values, robot) if problem.values else {}
    return Solution(exercise, results, tuple(steps), numeric, tuple(notes))


def _solve_cse(exercise: Exercise, robot, want: set[str]) -> Solution:
    """Kinematics as usual (results only), dynamics in CSE form from the fast path."""
    from robodyn.solvers.robots.cse.steps import cse_results

    results, steps = {}, []
    if want & {"kinematics", "jacobians"}:
        kin = forward_kinematics(robot)
        steps += [s for s in kinematics_steps(robot, kin, jacobians=False, detailed=False)
                  if "kinematics" in want]
        if "kinematics" in want:
            results["T"] = dict(zip(kin.names, kin.link_T))
            results["T0"] = dict(zip(kin.names, kin.T0))
            results["com0"] = dict(zip(kin.names, kin.com0))
    dynamic, dynamic_steps, notes, numeric = cse_results(robot, exercise.problem.values, want)
    results.update(dynamic)
    return Solution(exercise, results, tuple(steps + dynamic_steps), numeric, tuple(notes))


def _numeric(results: dict, values, robot) -> dict:
    """``results`` with ``values`` substituted (matched by symbol name), in readable form."""
    by_name = {getattr(k, "name", str(k)): v for k, v in values.items()}
    q, qd, qdd = robot.q, robot.qd, robot.qdd

    def substitute(x):
        if isinstance(x, bool):
            return x
        if isinstance(x, dict):
            return {k: substitute(v) for k, v in x.items()}
        mapping = {s: by_name[s.name] for s in x.free_symbols if s.name in by_name}
        x = x.xreplace(mapping)
        if isinstance(x, sp.MatrixBase):
            return readable_matrix(x, q, qd, qdd)
        return readable(x, q, qd, qdd)

    return {key: substitute(value) for key, value in results.items()}
