"""Solve a body exercise: mass, centre of mass, tensor at the centre of mass, tensors in frames.

In: an :class:`Exercise` whose problem is a :class:`BodyProblem`. Out: a :class:`Solution`
whose ``results`` hold ``mass``, ``center_of_mass`` (shape frame), ``inertia_com`` and
``inertia`` ({frame: tensor}) as asked by ``want`` (plus ``center_of_mass_in`` {frame: p_C^F}),
and whose steps show the integrals, the parallel-axis theorem and its inverse check.

One function per section, in the order of the solution: :func:`_mass_steps`,
:func:`_center_of_mass_steps`, :func:`_tensor_steps`, :func:`_frame_steps` (Steiner, from
:mod:`steiner`), :func:`_numeric_steps`. :class:`Sections` says which of them ``want`` asks
for; the integrals themselves are always computed (every later result needs them).

A composite body or a point mass is solved by :mod:`composite`, which shares the frames and
numbers sections with this module.

The mass symbol, when given, is what the symbolic results are written with: a uniform body
gets rho = m / V; a density field k f(x) with one free scale k gets k = m / ∫ f dV.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from robodyn.solvers.bodies import integrals as bodies
from robodyn.solvers.unevaluated import plus, times
from robodyn.solvers.bodies.steiner import com_in_frame, tensor_at_com, tensor_in_frame
from robodyn.solvers.exercise.model import BodyProblem, Exercise
from robodyn.solvers.steps import Step, Solution, section
from robodyn.solvers.expressions.units import unit_factor, unit_of

__all__ = ["solve_body", "Sections", "density_of", "mass_substitution", "frame_steps",
           "numeric_results", "numeric_steps"]

_AXES = "xyz"


@dataclass(frozen=True)
class Sections:
    """Which sections of the solution to build, from the exercise's ``want``.

    The mass section is always there (every other result is written with it)."""

    center_of_mass: bool
    tensor: bool
    frames: bool

    @classmethod
    def of(cls, want) -> "Sections":
        want = set(want)
        return cls(center_of_mass=bool(want & {"center_of_mass", "inertia_com", "inertia"}),
                   tensor=bool(want & {"inertia_com", "inertia"}), frames="inertia" in want)


def solve_body(exercise: Exercise) -> Solution:
    """Mass -> centre of mass -> tensor at the centre -> frames (Steiner) -> numbers."""
    problem: BodyProblem = exercise.problem  # type: ignore[assignment]
    body = problem.body
    if body.shape in ("composite", "point"):
        from robodyn.solvers.bodies.composite import solve_composite, solve_point
        return solve_composite(exercise) if body.shape == "composite" else solve_point(exercise)
    want = set(problem.want)
    sections = Sections.of(want)

    density, mass_scale = _density(body)
    integrals = bodies.integrate_body(body, density)
    region = integrals.region
    in_mass = _mass_substitution(body, integrals.mass, mass_scale)
    mass_symbolic = body.mass if body.mass is not None else integrals.mass
    tensor_com = sp.ImmutableMatrix(integrals.inertia_com.applyfunc(
        lambda expr: sp.factor(expr.subs(in_mass)) if in_mass else expr))

    steps = _mass_steps(region, density, integrals, in_mass)
    if sections.center_of_mass:
        steps += _center_of_mass_steps(region, density, integrals, mass_symbolic)
    if sections.tensor:
        steps += _tensor_steps(region, density, integrals, tensor_com, in_mass)

    results: dict = {}
    if "mass" in want:
        results["mass"] = integrals.mass if body.density is not None else mass_symbolic
    if "center_of_mass" in want:
        results["center_of_mass"] = integrals.center
    if "inertia_com" in want:
        results["inertia_com"] = tensor_com
    if sections.frames and problem.frames:
        frame_steps, frame_tensors, frame_coms = _frame_steps(problem.frames, integrals.center,
                                                              tensor_com, mass_symbolic)
        steps += frame_steps
        results["inertia"] = frame_tensors
        results["center_of_mass_in"] = frame_coms

    numeric = _numeric(problem, results, integrals.mass, mass_symbolic)
    steps += _numeric_steps(problem, numeric)
    return Solution(exercise=exercise, results=results, steps=tuple(steps), numeric=numeric)


def _mass_steps(region, density, integrals, in_mass: dict) -> list[Step]:
    """The volume element, the mass integral and, with a mass symbol, the density it fixes."""
    steps = [section("body.mass"),
             Step(f"body.volume_element.{region.coordinates}", data={"coordinates": region.coordinates}),
             Step("body.mass.integral", labels={"density": density},
                  forms=_integral_forms(region, density, integrals.mass))]
    if in_mass:
        scale, value = next(iter(in_mass.items()))
        steps.append(Step("body.density.from_mass", labels={"scale": scale}, forms=(value,)))
    return steps


def _center_of_mass_steps(region, density, integrals, mass_symbolic) -> list[Step]:
    """One integral per axis, divided by the mass, then the vector."""
    steps = [section("body.center_of_mass")]
    for k, axis in enumerate(_AXES):
        integrand = bodies.position(region)[k] * density
        forms = tuple(sp.Mul(1 / mass_symbolic, f, evaluate=False) if isinstance(f, sp.Integral) else f
                      for f in _integral_forms(region, integrand, integrals.center[k]))
        steps.append(Step("body.com.integral", labels={"axis": axis}, forms=forms))
    steps.append(Step("body.com.result", forms=(integrals.center,)))
    return steps


def _tensor_steps(region, density, integrals, tensor_com, in_mass: dict) -> list[Step]:
    """The six independent entries of the tensor at the centre of mass, then the tensor."""
    steps = [section("body.inertia_com")]
    relative = bodies.position(region) - integrals.center
    for entry, (i, j) in bodies.INERTIA_ENTRIES.items():
        integrand = bodies.inertia_integrand(relative, entry) * density
        forms = _integral_forms(region, integrand, integrals.inertia_com[i, j])
        if in_mass:
            forms = forms + (tensor_com[i, j],)
        a, b = (c for c in _AXES if c != entry[0]) if i == j else entry
        kind = "moment" if i == j else "product"
        steps.append(Step(f"body.inertia.integral.{kind}", labels={"entry": entry, "a": a, "b": b},
                          forms=forms))
    steps.append(Step("body.inertia_com.result", forms=(tensor_com,)))
    return steps


def _frame_steps(frames, center, tensor_com, mass) -> tuple[list[Step], dict, dict]:
    """Per frame: p_C^F (when given by its origin), Steiner, and the inverse check."""
    steps = [section("body.frames")]
    tensors, coms = {}, {}
    for frame in frames:
        labels = {"frame": frame.name}
        if frame.reading != "exact":   # a matrix of decimals: say how it was read
            steps.append(Step(f"body.frame.R.{frame.reading}", labels=labels, forms=(frame.R,)))
        if frame.p_com is not None:
            p = sp.ImmutableMatrix(frame.p_com)
        else:
            p = com_in_frame(center, frame.R, frame.origin)
            steps.append(Step("body.frame.com", labels=labels,
                              forms=(times(frame.R, plus(center, times(-1, frame.origin))), p)))
        tensor = tensor_in_frame(tensor_com, mass, frame.R, p)
        tensors[frame.name], coms[frame.name] = tensor, p
        steps.append(Step("body.frame.steiner", labels=labels,
                          forms=(_steiner_display(tensor_com, mass, frame.R, p), tensor)))
        # the reverse check, as the source does "en sentido inverso"
        p_back = sp.ImmutableMatrix(-frame.R.T * p)
        back = tensor_at_com(tensor, mass, frame.R, p)
        display = plus(times(frame.R.T, tensor, frame.R),
                       times(-mass, plus(times((p_back.T * p_back)[0, 0], sp.eye(3)),
                                         times(-1, p_back, p_back.T))))
        steps.append(Step("body.frame.inverse", labels=labels, forms=(display, back),
                          data={"p_back": p_back, "agrees": sp.simplify(back - tensor_com) == sp.zeros(3)}))
    return steps, tensors, coms


frame_steps = _frame_steps


_NUMERIC_KINDS = {"mass": "mass", "center_of_mass": "length", "inertia_com": "inertia"}


def _numeric_steps(problem: BodyProblem, numeric: dict) -> list[Step]:
    """The values used, then each numeric result in the exercise's units; none without values."""
    if not numeric:
        return []
    units = dict(problem.units)
    steps = [section("body.numeric"), Step("body.numeric.values", data={"values": dict(problem.values)})]
    for key, value in numeric.items():
        if key == "inertia":
            for name, tensor in value.items():
                steps.append(Step("body.numeric.inertia", labels={"frame": name}, forms=(tensor,),
                                  data={"unit": unit_of("inertia", units)}))
        else:
            steps.append(Step(f"body.numeric.{key}", forms=(value,),
                              data={"unit": unit_of(_NUMERIC_KINDS[key], units)}))
    return steps


def _density(body) -> tuple[sp.Expr, sp.Symbol | None]:
    """The density used in the integrals and the symbol that scales it, if any."""
    if body.density is not None:
        density = body.density
        coordinates = {b[0] for b in bodies.region_of(body).bounds}
        # a scale k is a symbol the density is proportional to: k f(x)
        scales = [s for s in density.free_symbols - coordinates
                  if density.subs(s, 0) == 0 and sp.simplify(density - s * sp.diff(density, s)) == 0]
        return density, (scales[0] if body.mass is not None and len(scales) == 1 else None)
    name = "lambda" if body.shape == "rod" else "rho"
    placeholder = sp.Symbol(name, positive=True)
    return placeholder, placeholder


def _mass_substitution(body, mass_integral: sp.Expr, scale: sp.Symbol | None) -> dict:
    """{scale: m / (∫ f dV)} so results read in the mass symbol; empty when no mass symbol."""
    if body.mass is None or scale is None:
        return {}
    per_unit = sp.factor(mass_integral / scale)
    return {scale: sp.factor(body.mass / per_unit)}


def _integral_forms(region, integrand: sp.Expr, value: sp.Expr) -> tuple:
    full = bodies.integral(region, integrand)
    partial = bodies.partial_integral(region, integrand) if value != 0 else None
    return (full, partial, value) if partial is not None and partial != full else (full, value)


def _steiner_display(tensor_com, mass, R, p):
    rotated = tensor_com if R == sp.eye(3) else times(R, tensor_com, R.T)
    return plus(rotated, times(mass, plus(times((p.T * p)[0, 0], sp.eye(3)), times(-1, p, p.T))))


def _numeric(problem: BodyProblem, results: dict, mass_integral: sp.Expr, mass_symbolic) -> dict:
    """The results with the exercise's values, in its units; {} without values."""
    if not problem.values:
        return {}
    subs = {symbol: quantity.si for symbol, quantity in problem.values.items()}
    if isinstance(mass_symbolic, sp.Symbol) and mass_symbolic not in subs:
        mass_value = mass_integral.subs(subs)
        if not mass_value.free_symbols:
            subs[mass_symbolic] = mass_value
    units = dict(problem.units)

    def number(expr, kind):
        value = expr.subs(subs)
        if value.free_symbols:
            return None
        return sp.Float(sp.N(value / unit_factor(kind, units), 15), 15)

    numeric: dict = {}
    for key, kind in _NUMERIC_KINDS.items():
        if key in results:
            value = results[key]
            converted = value.applyfunc(lambda e: number(e, kind)) if isinstance(value, sp.MatrixBase) \
                else number(value, kind)
            if converted is not None and not (isinstance(converted, sp.MatrixBase) and None in converted):
                numeric[key] = converted
    if "inertia" in results:
        tensors = {}
        for name, tensor in results["inertia"].items():
            values = [number(e, "inertia") for e in tensor]
            if None not in values:
                tensors[name] = sp.ImmutableMatrix(3, 3, values)
        if tensors:
            numeric["inertia"] = tensors
    return numeric


# shared with the composite and point solvers (:mod:`composite`)
density_of, mass_substitution = _density, _mass_substitution
numeric_results, numeric_steps = _numeric, _numeric_steps
