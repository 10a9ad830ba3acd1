"""Composite bodies and point masses, solved as a textbook does.

A composite (``shape: composite``) is solved part by part: each part's mass, its centre of
mass (in its own frame, then placed: p_i = o_i + A_i c_i) and its tensor about its own centre
(integrated as a single body would be; zero for a point mass), rotated to the body's axes
(A_i I_i A_i^T); then the composite's mass m = sum ± m_i and centre p_C = sum ± m_i p_i / m;
each tensor shifted to p_C (Steiner, d_i = p_i - p_C); their sum I^C; then the requested
frames and numbers as for any body (:mod:`solver`). A removed part counts with a minus.

A point body (``shape: point``) has its mass at its origin and no tensor of its own.

``results`` keep the contract's names (mass, center_of_mass, inertia_com, inertia,
center_of_mass_in) and add ``parts``: ``{name: {mass, center_of_mass, inertia_com}}`` (the
centre in the body's frame; the tensor about the part's centre along its own axes).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from robodyn.solvers.bodies import integrals as bodies
from robodyn.solvers.bodies.solver import Sections, density_of, frame_steps, mass_substitution, \
    numeric_results, numeric_steps
from robodyn.solvers.bodies.steiner import steiner_term
from robodyn.solvers.bodies.tidy import tidy
from robodyn.solvers.exercise.model import Body, BodyProblem, Exercise, Part
from robodyn.solvers.steps import Solution, Step, section
from robodyn.solvers.unevaluated import plus, times

__all__ = ["solve_composite", "solve_point", "PartResult", "part_result"]

_ZERO = sp.ImmutableMatrix([0, 0, 0])


@dataclass(frozen=True)
class PartResult:
    """One part worked out on its own: ``center_own`` and ``tensor_own`` in its own frame."""

    part: Part
    mass: sp.Expr
    center_own: sp.ImmutableMatrix
    tensor_own: sp.ImmutableMatrix
    mass_forms: tuple          # the forms of its mass step (the integral, or the given mass)

    @property
    def sign(self) -> int:
        return -1 if self.part.remove else 1

    @property
    def rotated(self) -> bool:
        return self.part.attitude != sp.eye(3)

    @property
    def center(self) -> sp.ImmutableMatrix:
        """p_i = o_i + A_i c_i, in the body's frame."""
        return sp.ImmutableMatrix(self.part.position + self.part.attitude * self.center_own).applyfunc(tidy)

    @property
    def tensor_body_axes(self) -> sp.ImmutableMatrix:
        A = self.part.attitude
        return sp.ImmutableMatrix(A * self.tensor_own * A.T).applyfunc(tidy)


def part_result(part: Part) -> PartResult:
    """Mass, centre and tensor of one part, integrated as a single body (a point: none)."""
    body: Body = part.body
    if body.shape == "point":
        return PartResult(part, body.mass, _ZERO, sp.ImmutableMatrix(sp.zeros(3)), (body.mass,))
    density, scale = density_of(body)
    integrals = bodies.integrate_body(body, density)
    in_mass = mass_substitution(body, integrals.mass, scale)
    tensor = integrals.inertia_com.applyfunc(lambda e: tidy(e.subs(in_mass)) if in_mass else e)
    if body.mass is not None:
        return PartResult(part, body.mass, integrals.center, sp.ImmutableMatrix(tensor), (body.mass,))
    forms = (bodies.integral(integrals.region, density), integrals.mass)
    return PartResult(part, integrals.mass, integrals.center, sp.ImmutableMatrix(tensor), forms)


def solve_point(exercise: Exercise) -> Solution:
    """A point mass: m, p_C = 0, I^C = 0, then its frames (Steiner alone) and numbers."""
    problem: BodyProblem = exercise.problem  # type: ignore[assignment]
    mass = problem.body.mass
    sections = Sections.of(problem.want)
    zero = sp.ImmutableMatrix(sp.zeros(3))
    steps = [section("body.mass"), Step("body.point.mass", forms=(mass,))]
    if sections.center_of_mass:
        steps += [section("body.center_of_mass"), Step("body.point.com", forms=(_ZERO,))]
    if sections.tensor:
        steps += [section("body.inertia_com"), Step("body.point.inertia", forms=(zero,))]
    return _finish(exercise, steps, mass, _ZERO, zero, {})


def solve_composite(exercise: Exercise) -> Solution:
    """Parts -> composite mass and centre -> each tensor rotated and shifted -> their sum."""
    problem: BodyProblem = exercise.problem  # type: ignore[assignment]
    sections = Sections.of(problem.want)
    results = [part_result(part) for part in problem.body.parts]
    steps = [section("body.parts")]
    for result in results:
        steps += _part_steps(result)
    listing = [(r.part.name, r.part.remove) for r in results]
    mass = tidy(sum(r.sign * r.mass for r in results))
    steps += [section("body.mass"),
              Step("body.composite.mass", forms=(_signed_sum(r.sign * r.mass for r in results), mass),
                   data={"parts": listing})]
    center = sp.ImmutableMatrix(sum((r.sign * r.mass * r.center for r in results), sp.zeros(3, 1)) / mass
                                ).applyfunc(tidy)
    tensor = sp.ImmutableMatrix(sp.zeros(3))
    if sections.center_of_mass:
        display = times(1 / mass, plus(*(times(r.sign * r.mass, r.center) for r in results)))
        steps += [section("body.center_of_mass"),
                  Step("body.composite.com", forms=(display, center), data={"parts": listing})]
    shifted = []
    for r in results:
        d = sp.ImmutableMatrix(r.center - center).applyfunc(tidy)
        total = sp.ImmutableMatrix(r.tensor_body_axes + steiner_term(r.mass, d)).applyfunc(tidy)
        shifted.append((r, d, total))
        tensor += r.sign * total
    tensor = sp.ImmutableMatrix(tensor).applyfunc(tidy)
    if sections.tensor:
        steps.append(section("body.inertia_com"))
        for r, d, total in shifted:
            labels = {"part": r.part.name}
            display = plus(r.tensor_body_axes, steiner_term(r.mass, d).applyfunc(tidy))
            if all(entry == 0 for entry in d):
                steps.append(Step("body.part.same_centre", labels=labels, forms=(total,)))
                continue
            steps.append(Step("body.part.steiner", labels=labels, forms=(d,)))
            steps.append(Step("body.part.shifted", labels=labels, forms=(display, total)))
        steps.append(Step("body.composite.inertia", forms=(tensor,), data={"parts": listing}))
    per_part = {r.part.name: {"mass": r.mass, "center_of_mass": r.center, "inertia_com": r.tensor_own}
                for r in results}
    return _finish(exercise, steps, mass, center, tensor, {"parts": per_part})


def _part_steps(r: PartResult) -> list[Step]:
    labels = {"part": r.part.name}
    data = {"removed": r.part.remove}
    integrated = len(r.mass_forms) > 1
    steps = [Step("body.part.mass.integral" if integrated else f"body.part.mass.{_given(r)}",
                  labels=labels, forms=r.mass_forms, data=data)]
    if r.part.reading != "exact":
        steps.append(Step(f"body.part.attitude.{r.part.reading}", labels=labels, forms=(r.part.attitude,)))
    if r.part.body.shape == "point":
        steps.append(Step("body.part.point", labels=labels, forms=(r.center,)))
        return steps
    at_origin = all(entry == 0 for entry in r.center_own)
    if not at_origin:
        steps.append(Step("body.part.own", labels=labels, forms=(r.center_own,)))
    steps.append(Step("body.part.inertia", labels=labels, forms=(r.tensor_own,)))
    A = r.part.attitude
    if at_origin:
        steps.append(Step("body.part.at_origin", labels=labels, forms=(r.center,)))
        if r.rotated:
            steps.append(Step("body.part.rotated", labels=labels,
                              forms=(times(A, r.tensor_own, A.T), r.tensor_body_axes)))
    elif r.rotated:
        steps.append(Step("body.part.center.rotated", labels=labels,
                          forms=(plus(r.part.position, times(A, r.center_own)), r.center)))
        steps.append(Step("body.part.rotated", labels=labels,
                          forms=(times(A, r.tensor_own, A.T), r.tensor_body_axes)))
    else:
        steps.append(Step("body.part.center", labels=labels,
                          forms=(plus(r.part.position, r.center_own), r.center)))
    return steps


def _given(r: PartResult) -> str:
    return "point" if r.part.body.shape == "point" else "given"


def _signed_sum(terms) -> sp.Expr:
    """m_1 - m_2 + ... with the parts' masses substituted, left unevaluated."""
    return sp.Add(*terms, evaluate=False)


def _finish(exercise: Exercise, steps: list, mass, center, tensor, extra: dict) -> Solution:
    """The results ``want`` asks for, the frames (Steiner from p_C) and the numbers."""
    problem: BodyProblem = exercise.problem  # type: ignore[assignment]
    want = set(problem.want)
    sections = Sections.of(want)
    results: dict = {}
    if "mass" in want:
        results["mass"] = mass
    if "center_of_mass" in want:
        results["center_of_mass"] = center
    if "inertia_com" in want:
        results["inertia_com"] = tensor
    if sections.frames and problem.frames:
        more, tensors, coms = frame_steps(problem.frames, center, tensor, mass)
        steps += more
        results["inertia"] = tensors
        results["center_of_mass_in"] = coms
    results.update(extra)
    numeric = numeric_results(problem, results, mass, mass)
    steps += numeric_steps(problem, numeric)
    return Solution(exercise=exercise, results=results, steps=tuple(steps), numeric=numeric)
