"""Solve a robot exercise: kinematics, Jacobians, energies, dynamics, M/C/G, skew-symmetry.

In: an :class:`~robodyn.solvers.exercise.model.Exercise` whose problem is a ``RobotProblem``.
Out: a :class:`~robodyn.solvers.steps.Solution` whose ``results`` hold what ``want`` asks
for (keys of the JSON contract plus extras: ``T``, ``T0``, ``com0``, ``Jv``, ``Jw``,
``Jw_link``, ``kinetic_energy``, ``potential_energy``, ``lagrangian``, ``tau``, ``M``,
``C``, ``G``, ``tool_wrench_torque``, ``M_motor``, ``friction``, ``Mdot``,
``Mdot_minus_2C``, ``skew_symmetric``, ``methods_agree``), frame dicts keyed "1".."N" and
"e"; ``numeric`` the same with ``values`` substituted (and, with a ``state``, in numbers
there); ``steps`` in the source document's order; ``notes`` (methods agree, skew-symmetry).

τ = (M + M_motor) q̈ + C q̇ + G + friction + tool_wrench_torque: ``M`` is the links' inertia
matrix and ``G`` gravity alone (:mod:`~robodyn.solvers.robots.drive`).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Protocol

import sympy as sp

from robodyn.solvers.exercise.model import Exercise, RobotProblem
from robodyn.solvers.robots.cross_check import Unreadable, methods_agree
from robodyn.solvers.robots.drive import drive_steps, drive_torque, friction_torque, motor_matrix, \
    tool_wrench_torque
from robodyn.solvers.robots.euler_lagrange import energies, lagrange_equations
from robodyn.solvers.robots.kinematics import forward_kinematics, kinematics_steps
from robodyn.solvers.robots.matrix_form import factorize
from robodyn.solvers.robots.newton_euler import newton_euler
from robodyn.solvers.robots.numbers import at_state, state_mapping, state_steps
from robodyn.solvers.robots.simplify import readable, readable_matrix
from robodyn.solvers.robots.symbols import by_name, grouping_symbols, substitute
from robodyn.solvers.robots.trig_zero import identically_zero
from robodyn.solvers.steps import Note, Solution, Step

__all__ = ["solve_robot", "DETAILED_MAX_JOINTS", "FORMS", "Wanted", "InverseDynamics"]

DETAILED_MAX_JOINTS = 4   # beyond this, steps record results only (no substituted forms)

FORMS = ("auto", "readable", "cse")


@dataclass(frozen=True)
class Wanted:
    """Which sections an exercise's ``want`` asks for; each is produced (or not) at its source."""

    kinematics: bool
    jacobians: bool
    energies: bool
    dynamics: bool
    matrices: bool
    skew_symmetry: bool

    @classmethod
    def of(cls, want) -> "Wanted":
        return cls(*(f.name in want for f in fields(cls)))

    @property
    def tau(self) -> bool:
        """Whether τ is needed: for itself, for M, C, G or for the skew-symmetry."""
        return self.dynamics or self.matrices or self.skew_symmetry


class InverseDynamics(Protocol):
    """What both methods give (:class:`~robodyn.solvers.robots.newton_euler.NewtonEuler`,
    :class:`~robodyn.solvers.robots.euler_lagrange.EulerLagrange`): τ and its steps."""

    tau: sp.ImmutableMatrix
    steps: tuple[Step, ...]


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
    robot, wanted, method = problem.robot, Wanted.of(problem.want), problem.method
    n = len(robot.links)
    if form == "cse" or (form == "auto" and n > DETAILED_MAX_JOINTS):
        return _solve_cse(exercise, robot, wanted)
    detailed = n <= DETAILED_MAX_JOINTS
    kin = forward_kinematics(robot)
    results, steps, notes = {}, [], []

    steps += kinematics_steps(robot, kin, kinematics=wanted.kinematics,
                              jacobians=wanted.jacobians, detailed=detailed)
    results.update(_kinematics_results(kin, wanted.kinematics, wanted.jacobians))

    use_ne = method in ("newton-euler", "both") and wanted.tau
    use_el = method in ("euler-lagrange", "both") and wanted.tau
    ne = newton_euler(robot, kin, detailed=detailed) if use_ne else None
    found = energies(robot, kin, detailed=detailed) if use_el or wanted.energies else None
    el_tau, el_steps = lagrange_equations(robot, kin, found, detailed=detailed) if use_el else (None, ())
    grouping = grouping_symbols(robot)
    wrench = tool_wrench_torque(robot, kin) if wanted.tau else None
    wrench = readable_matrix(wrench, robot.qd, robot.qdd, grouping) if wrench is not None else None
    if use_ne:
        steps += ne.steps
        if wrench is not None:
            tool = "e" if robot.tool is not None else str(n + 1)
            steps.append(Step("ne.tool_wrench", {"e": tool}, (wrench,)))
    if use_el or wanted.energies:
        steps += found.steps
    if use_el:
        steps += el_steps
    if wanted.energies:
        results["kinetic_energy"] = found.kinetic_energy
        results["potential_energy"] = found.potential_energy
        results["lagrangian"] = found.lagrangian

    if wanted.tau:
        links_tau = ne.tau if use_ne else el_tau
        extra = drive_torque(robot)
        tau = links_tau if extra is None else readable_matrix(links_tau + extra, robot.qd,
                                                              robot.qdd, grouping)
        steps += drive_steps(robot, links_tau, tau if wanted.dynamics else None,
                             lambda x: readable_matrix(x, robot.qd, robot.qdd, grouping))
        if wanted.dynamics:
            results["tau"] = tau
        results.update(_extra_terms(robot, wrench))
        agree = _methods_agree(robot, kin, ne, el_tau, wrench, detailed)
        if agree is not None:
            results["methods_agree"] = agree
            notes.append(Note("note.methods_agree" if agree else "note.methods_differ"))
        if wanted.matrices or wanted.skew_symmetry:
            fact = factorize(robot, links_tau, found.M if use_el else None, grouping,
                             matrices=wanted.matrices, skew_symmetry=wanted.skew_symmetry,
                             wrench=wrench)
            steps += fact.steps
            if wanted.matrices:
                results.update(M=fact.M, C=fact.C, G=fact.G)
            if wanted.skew_symmetry:
                results.update(Mdot=fact.Mdot, Mdot_minus_2C=fact.Mdot_minus_2C,
                               skew_symmetric=fact.skew_symmetric)
                notes.append(Note("note.skew_symmetric" if fact.skew_symmetric
                                  else "note.not_skew_symmetric"))

    numeric, numeric_steps = _numbers(problem, results)
    return Solution(exercise, results, tuple(steps + numeric_steps), numeric, tuple(notes))


def _methods_agree(robot, kin, ne, el_tau, wrench, detailed: bool) -> bool | None:
    """Whether Newton-Euler and Euler-Lagrange give the same links' τ (None: not checked).

    Both shown: their readable τ are compared. One shown (up to DETAILED_MAX_JOINTS joints):
    the other is derived quietly in exact polynomial arithmetic and compared with it
    (:mod:`~robodyn.solvers.robots.cross_check`); a robot outside that ring (floats, angle
    offsets such as π/6) has the other method computed by sympy instead.
    """
    if ne is not None and el_tau is not None:
        return all(identically_zero(a - b) for a, b in zip(ne.tau, el_tau))
    if not detailed:
        return None
    shown, tau = ("newton-euler", ne.tau) if ne is not None else ("euler-lagrange", el_tau)
    try:
        return methods_agree(robot, kin, tau, shown, wrench)
    except Unreadable:
        if ne is None:
            other = newton_euler(robot, kin, detailed=False).tau
        else:
            other = lagrange_equations(robot, kin, energies(robot, kin, detailed=False),
                                       detailed=False)[0]
        return all(identically_zero(a - b) for a, b in zip(tau, other))


def _extra_terms(robot, wrench) -> dict:
    """The terms of τ beyond M q̈ + C q̇ + G that this robot has, as results."""
    found = {"tool_wrench_torque": wrench, "M_motor": motor_matrix(robot),
             "friction": friction_torque(robot)}
    return {key: value for key, value in found.items() if value is not None}


def _numbers(problem: RobotProblem, results: dict) -> tuple[dict, list]:
    """``numeric`` (values put in; at the state, all numbers) and the numeric steps."""
    if problem.state is not None:
        numeric = at_state(results, state_mapping(problem.robot, problem.values, problem.state))
        return numeric, state_steps(problem.robot, problem.state, numeric)
    return (_numeric(results, problem.values, problem.robot) if problem.values else {}), []


def _kinematics_results(kin, kinematics: bool, jacobians: bool) -> dict:
    """T, T0, com0 (kinematics) and Jv, Jw, Jw_link (jacobians), keyed by frame name."""
    results = {}
    if kinematics:
        results["T"] = dict(zip(kin.names, kin.link_T))
        results["T0"] = dict(zip(kin.names, kin.T0))
        results["com0"] = dict(zip(kin.names, kin.com0))
    if jacobians:
        results["Jv"] = dict(zip(kin.names, kin.Jv))
        results["Jw"] = dict(zip(kin.names, kin.Jw))
        results["Jw_link"] = dict(zip(kin.names, kin.Jw_link))
    return results


def _solve_cse(exercise: Exercise, robot, wanted: Wanted) -> Solution:
    """Kinematics as usual (results only), dynamics in CSE form from the fast path."""
    from robodyn.solvers.robots.cse.steps import cse_results

    results, steps = {}, []
    if wanted.kinematics:
        kin = forward_kinematics(robot)
        steps += kinematics_steps(robot, kin, jacobians=False, detailed=False)
        results.update(_kinematics_results(kin, kinematics=True, jacobians=False))
    problem = exercise.problem
    # the tool wrench's torques are a CSE block of their own, made by cse_results
    extra = _extra_terms(robot, None) if wanted.tau else {}
    results, dynamic_steps, notes, numeric = cse_results(robot, problem.values,
                                                         tau=wanted.dynamics,
                                                         matrices=wanted.matrices,
                                                         before=results, after=extra)
    numeric_steps = []
    if problem.state is not None:
        named = state_mapping(robot, problem.values, problem.state)
        numeric = at_state({**results, **numeric}, named)
        numeric_steps = state_steps(robot, problem.state, numeric)
    return Solution(exercise, results, tuple(steps + dynamic_steps + numeric_steps), numeric,
                    tuple(notes))


def _numeric(results: dict, values, robot) -> dict:
    """``results`` with ``values`` substituted (matched by symbol name), in readable form."""
    named = by_name(values)
    qd, qdd = robot.qd, robot.qdd

    def put(x):
        if isinstance(x, bool):
            return x
        if isinstance(x, dict):
            return {k: put(v) for k, v in x.items()}
        x = substitute(x, named)
        if isinstance(x, sp.MatrixBase):
            return readable_matrix(x, qd, qdd)
        return readable(x, qd, qdd)

    return {key: put(value) for key, value in results.items()}


# shared with the per-student variants (solvers/variants/solution.py): numbers at new values
numeric_at_values = _numeric
