"""Solve a body exercise: mass, centre of mass, tensor at the centre of mass, tensors in frames.

In: an :class:`Exercise` whose problem is a :class:`BodyProblem`. Out: a :class:`Solution`
whose ``results`` hold ``mass``, ``center_of_mass`` (shape frame), ``inertia_com`` and
``inertia`` ({frame: tensor}) as asked by ``want`` (plus ``center_of_mass_in`` {frame: p_C^F}),
and whose steps show the integrals, the parallel-axis theorem and its inverse check.

The mass symbol, when given, is what the symbolic results are written with: a uniform body
gets rho = m / V; a density field k f(x) with one free scale k gets k = m / ∫ f dV.
"""

from __future__ import annotations

import sympy as sp

from robodyn.solvers.bodies import integrals as bodies
from robodyn.solvers.unevaluated import plus, times
from robodyn.solvers.bodies.steiner import com_in_frame, steiner_term, tensor_at_com, tensor_in_frame
from robodyn.solvers.exercise.model import BodyProblem, Exercise
from robodyn.solvers.steps import Step, Solution, section
from robodyn.solvers.expressions.units import unit_factor, unit_of

__all__ = ["solve_body"]

_AXES = "xyz"


def solve_body(exercise: Exercise) -> Solution:
    problem: BodyProblem = exercise.problem  # type: ignore[assignment]
    body = problem.body
    want = set(problem.want)
    steps: list[Step] = []
    region = bodies.region_of(body)

    density, mass_scale = _density(body)
    integrals = bodies.integrate_body(body, density)
    in_mass = _mass_substitution(body, integrals.mass, mass_scale)
    mass_symbolic = body.mass if body.mass is not None else integrals.mass

    def written(expr):
        return sp.factor(expr.subs(in_mass)) if in_mass else expr

    steps.append(section("body.mass"))
    steps.append(Step(f"body.volume_element.{region.coordinates}",
                      data={"coordinates": region.coordinates}))
    steps.append(Step("body.mass.integral", labels={"density": density},
                      forms=_integral_forms(region, density, integrals.mass)))
    if in_mass:
        scale, value = next(iter(in_mass.items()))
        steps.append(Step("body.density.from_mass", labels={"scale": scale}, forms=(value,)))

    show_com = bool(want & {"center_of_mass", "inertia_com", "inertia"})
    show_tensor = bool(want & {"inertia_com", "inertia"})
    if show_com:
        steps.append(section("body.center_of_mass"))
    for k, axis in enumerate(_AXES if show_com else ()):
        integrand = bodies.position(region)[k] * density
        forms = tuple(sp.Mul(1 / mass_symbolic, f, evaluate=False) if isinstance(f, sp.Integral) else f
                      for f in _integral_forms(region, integrand, integrals.center[k]))
        steps.append(Step("body.com.integral", labels={"axis": axis}, forms=forms))
    if show_com:
        steps.append(Step("body.com.result", forms=(integrals.center,)))
        if show_tensor:
            steps.append(section("body.inertia_com"))
    relative = bodies.position(region) - integrals.center
    tensor_com = sp.ImmutableMatrix(integrals.inertia_com.applyfunc(written))
    for entry, (i, j) in (bodies.INERTIA_ENTRIES.items() if show_tensor else ()):
        integrand = bodies.inertia_integrand(relative, entry) * density
        forms = _integral_forms(region, integrand, integrals.inertia_com[i, j])
        if in_mass:
            forms = forms + (tensor_com[i, j],)
        a, b = (c for c in _AXES if c != entry[0]) if i == j else entry
        kind = "moment" if i == j else "product"
        steps.append(Step(f"body.inertia.integral.{kind}", labels={"entry": entry, "a": a, "b": b},
                          forms=forms))
    if show_tensor:
        steps.append(Step("body.inertia_com.result", forms=(tensor_com,)))

    results: dict = {}
    mass_result = integrals.mass if body.density is not None else mass_symbolic
    if "mass" in want:
        results["mass"] = mass_result
    if "center_of_mass" in want:
        results["center_of_mass"] = integrals.center
    if "inertia_com" in want:
        results["inertia_com"] = tensor_com

    frame_tensors, frame_coms = {}, {}
    frames = problem.frames if "inertia" in want else ()
    if frames:
        steps.append(section("body.frames"))
    for frame in frames:
        labels = {"frame": frame.name}
        if frame.p_com is not None:
            p = sp.ImmutableMatrix(frame.p_com)
        else:
            p = com_in_frame(integrals.center, frame.R, frame.origin)
            steps.append(Step("body.frame.com", labels=labels,
                              forms=(times(frame.R, plus(integrals.center, times(-1, frame.origin))), p)))
        tensor = tensor_in_frame(tensor_com, mass_symbolic, frame.R, p)
        frame_tensors[frame.name], frame_coms[frame.name] = tensor, p
        steps.append(Step("body.frame.steiner", labels=labels,
                          forms=(_steiner_display(tensor_com, mass_symbolic, frame.R, p), tensor)))
        # the reverse check, as the source does "en sentido inverso"
        p_back = sp.ImmutableMatrix(-frame.R.T * p)
        back = tensor_at_com(tensor, mass_symbolic, frame.R, p)
        display = plus(times(frame.R.T, tensor, frame.R),
                       times(-mass_symbolic, plus(times((p_back.T * p_back)[0, 0], sp.eye(3)),
                                                  times(-1, p_back, p_back.T))))
        steps.append(Step("body.frame.inverse", labels=labels, forms=(display, back),
                          data={"p_back": p_back, "agrees": sp.simplify(back - tensor_com) == sp.zeros(3)}))
    if "inertia" in want and frame_tensors:
        results["inertia"] = frame_tensors
    if frame_coms:
        results["center_of_mass_in"] = frame_coms

    numeric = _numeric(problem, results, integrals.mass, mass_symbolic)
    if numeric:
        steps.append(section("body.numeric"))
        steps.append(Step("body.numeric.values", data={"values": dict(problem.values)}))
        for key, value in numeric.items():
            if key == "inertia":
                for name, tensor in value.items():
                    steps.append(Step("body.numeric.inertia", labels={"frame": name}, forms=(tensor,),
                                      data={"unit": unit_of("inertia", dict(problem.units))}))
            else:
                kind = {"mass": "mass", "center_of_mass": "length", "inertia_com": "inertia",
                        "center_of_mass_in": "length"}[key]
                if key == "center_of_mass_in":
                    continue
                steps.append(Step(f"body.numeric.{key}", forms=(value,),
                                  data={"unit": unit_of(kind, dict(problem.units))}))
    return Solution(exercise=exercise, results=results, steps=tuple(steps), numeric=numeric)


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
    for key, kind in (("mass", "mass"), ("center_of_mass", "length"), ("inertia_com", "inertia")):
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
