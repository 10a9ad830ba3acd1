"""Exercise YAML -> validated, frozen :class:`~robodyn.solvers.exercise.model.Exercise`.

``load_exercise(path)`` reads with ``yaml.safe_load`` semantics (see :mod:`yaml_source`),
rejects unknown keys, checks shapes, and parses every formula with robodyn's own parser.
Any problem is an :class:`ExerciseError` with the file, line and key and a hint.

Symbols are real; names used as masses, densities, dimensions, lengths of the DH table,
centres of mass, principal inertias or the size of gravity are positive. Joint variables
are real and never positive.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import sympy as sp

from robodyn.solvers.exercise import model as m
from robodyn.solvers.errors import ExerciseError, ExpressionError
from robodyn.solvers.exercise.field_reader import FieldReader
from robodyn.solvers.exercise.files import find_files
from robodyn.solvers.expressions.units import DIMENSIONS, parse_quantity, parse_unit
from robodyn.solvers.exercise.yaml_source import read_yaml

__all__ = ["load_exercise", "is_exercise_file", "exercise_files"]

_TOP_KEYS = ("id", "number", "title", "statement", "kind", "points")
_KIND_KEYS = {
    "concept": ("answer", "keywords"),
    "body": ("body", "frames", "want", "values", "units"),
    "robot": ("robot", "method", "want", "values"),
}
_SHAPE_DIMENSIONS = {
    "cuboid": ("x", "y", "z"),
    "cylinder": ("radius", "height"),
    "tube": ("inner_radius", "outer_radius", "height"),
    "cone": ("radius", "height"),
    "sphere": ("radius",),
    "rod": ("length",),
}
_COORDINATES = {"cartesian": ("x", "y", "z"), "cylindrical": ("r", "phi", "z"),
                "spherical": ("r", "theta", "phi")}
_LINK_KEYS = ("joint", "q", "alpha", "a", "d", "theta", "offset", "mass", "com", "inertia")


def load_exercise(path: str | Path) -> m.Exercise:
    """Load and validate one exercise file."""
    data, lines = read_yaml(path)
    name = str(path)
    # First pass: learn which names play a positive role; second: build with final symbols.
    roles = _SymbolRoles()
    _build(FieldReader(data, lines, name, roles.provisional), roles, Path(path))
    symbols = roles.final_symbols()
    return _build(FieldReader(data, lines, name, lambda n: symbols[n]), roles, Path(path), symbols)


def exercise_files(paths, *, recursive: bool = False, hint: str | None = None) -> list[Path]:
    """The exercise files named in ``paths`` or found in its folders (``*.yaml``/``*.yml``,
    sorted; answer files are skipped). A path that does not exist is an ExerciseError."""
    return find_files(paths, suffixes=(".yaml", ".yml"), recursive=recursive,
                      keep=is_exercise_file, hint=hint)


def is_exercise_file(path: str | Path) -> bool:
    """Cheap check used when scanning folders: a YAML mapping with ``id`` and ``kind``."""
    try:
        data, _ = read_yaml(path)
    except ExerciseError:
        return True  # let the real load report the problem
    return isinstance(data, dict) and "kind" in data and "student" not in data


class _SymbolRoles:
    """Collects the names of a file and which of them must be positive."""

    def __init__(self) -> None:
        self.names: dict[str, sp.Symbol] = {}
        self.positive: set[str] = set()
        self.joint: set[str] = set()

    def provisional(self, name: str) -> sp.Symbol:
        return self.names.setdefault(name, sp.Symbol(name, real=True))

    def mark_positive(self, *exprs: Any) -> None:
        for expr in exprs:
            if isinstance(expr, sp.Basic):
                self.positive.update(s.name for s in expr.free_symbols)

    def final_symbols(self) -> dict[str, sp.Symbol]:
        result = {}
        for name in self.names:
            positive = name in self.positive and name not in self.joint
            result[name] = sp.Symbol(name, positive=True) if positive else sp.Symbol(name, real=True)
        return result


def _build(r: FieldReader, roles: _SymbolRoles, path: Path,
           symbols: dict[str, sp.Symbol] | None = None) -> m.Exercise:
    if not isinstance(r.data, dict):
        raise r.error((), "an exercise file must be a YAML mapping",
                      hint="start with 'id: ...', 'kind: ...' lines, not a list or a plain value")
    top = r.data
    if "kind" not in top:
        raise r.error((), "missing key 'kind'", hint="add 'kind: concept', 'kind: body' or 'kind: robot'")
    kind = r.string(("kind",), ("concept", "body", "robot"))
    r.mapping((), _TOP_KEYS + _KIND_KEYS[kind], required=("id", "kind", "statement"))
    exercise_id = r.string(("id",))
    number = r.integer(("number",)) if "number" in top else None
    title = _text(r, ("title",)) if "title" in top else m.Text(es=exercise_id, en=exercise_id)
    statement = _text(r, ("statement",))
    points = _points(r) if "points" in top else {}
    if kind == "concept":
        problem: m.Problem = _concept(r)
    elif kind == "body":
        problem = _body_problem(r, roles)
    else:
        problem = _robot_problem(r, roles)
    return m.Exercise(id=exercise_id, number=number, title=title, statement=statement, kind=kind,
                      problem=problem, source=path, points=points, symbols=symbols or {})


def _text(r: FieldReader, path: tuple) -> m.Text:
    value = r.get(path)
    if isinstance(value, dict):
        r.mapping(path, ("es", "en"))
        if not value:
            raise r.error(path, "give the text in at least one language", hint="es: ... and/or en: ...")
        return m.Text(**{lang: r.string(path + (lang,)) for lang in value})
    text = r.string(path)
    return m.Text(es=text, en=text)


def _points(r: FieldReader) -> dict[str, float]:
    value = r.get(("points",))
    if not isinstance(value, dict):
        raise r.error(("points",), "expected a mapping item: points", hint="e.g. points: {tau.1: 2}")
    result = {}
    for item in value:
        number = r.number(("points", item))
        if number < 0:
            raise r.error(("points", item), "points cannot be negative")
        result[str(item)] = float(number)
    return result


def _want(r: FieldReader, allowed: tuple[str, ...]) -> tuple[str, ...]:
    if not r.has(("want",)):
        return allowed
    items = r.sequence(("want",))
    return tuple(r.string(("want", i), allowed) for i in range(len(items)))


def _concept(r: FieldReader) -> m.ConceptProblem:
    if not r.has(("answer",)):
        raise r.error((), "missing key 'answer'", hint="a concept exercise gives its model answer")
    keywords = ()
    if r.has(("keywords",)):
        items = r.sequence(("keywords",))
        keywords = tuple(r.string(("keywords", i)) for i in range(len(items)))
    return m.ConceptProblem(answer=_text(r, ("answer",)), keywords=keywords)


# -- bodies ----------------------------------------------------------------------------
def _body_problem(r: FieldReader, roles: _SymbolRoles) -> m.BodyProblem:
    if not r.has(("body",)):
        raise r.error((), "missing key 'body'", hint="describe the body: shape, dimensions, mass")
    body = _body(r, roles)
    frames = _frames(r) if r.has(("frames",)) else ()
    units = _units(r) if r.has(("units",)) else {}
    values = _body_values(r, body) if r.has(("values",)) else {}
    return m.BodyProblem(body=body, frames=frames, want=_want(r, m.BODY_WANTS), values=values,
                         units=units)


def _body(r: FieldReader, roles: _SymbolRoles) -> m.Body:
    p = ("body",)
    r.mapping(p, ("shape", "dimensions", "mass", "density", "region"), required=("shape",))
    shape = r.string(p + ("shape",), m.SHAPES)
    mass = r.expression(p + ("mass",)) if r.has(p + ("mass",)) else None
    density = r.expression(p + ("density",)) if r.has(p + ("density",)) else None
    if mass is None and density is None:
        raise r.error(p, "give the mass, the density or both", hint="add 'mass: m' or 'density: rho'")
    region = None
    dimensions: dict[str, sp.Expr] = {}
    if shape == "custom":
        if r.has(p + ("dimensions",)):
            raise r.error(p + ("dimensions",), "a custom body has a region, not dimensions")
        if not r.has(p + ("region",)):
            raise r.error(p, "missing key 'region'", hint="give coordinates and bounds of the region")
        if density is None:
            raise r.error(p, "a custom body needs its density", hint="add 'density: rho'")
        region = _region(r, p + ("region",))
        coordinates = {bound[0] for bound in region.bounds}
        for _, low, high in region.bounds:  # sizes of the region are lengths (or angles): positive
            roles.mark_positive(*(s for s in (low.free_symbols | high.free_symbols) - coordinates))
    else:
        if r.has(p + ("region",)):
            raise r.error(p + ("region",), f"a {shape} is given by dimensions, not a region",
                          hint="use shape: custom for a region")
        names = _SHAPE_DIMENSIONS[shape]
        if not r.has(p + ("dimensions",)):
            raise r.error(p, "missing key 'dimensions'", hint=f"a {shape} needs {', '.join(names)}")
        r.mapping(p + ("dimensions",), names, required=names)
        dimensions = {n: r.expression(p + ("dimensions", n)) for n in names}
    roles.mark_positive(mass, *dimensions.values())
    if density is not None and region is None:
        roles.mark_positive(density)
    return m.Body(shape=shape, dimensions=dimensions, mass=mass, density=density, region=region)


def _region(r: FieldReader, p: tuple) -> m.Region:
    r.mapping(p, ("coordinates", "bounds"), required=("coordinates", "bounds"))
    system = r.string(p + ("coordinates",), tuple(_COORDINATES))
    names = _COORDINATES[system]
    bounds_map = r.mapping(p + ("bounds",), names, required=names)
    bounds = []
    for name in bounds_map:  # file order is innermost first
        bp = p + ("bounds", name)
        r.sequence(bp, 2)
        bounds.append((r.symbol(name), r.expression(bp + (0,)), r.expression(bp + (1,))))
    # a bound may only use the coordinates integrated after it (outer ones)
    for position, (coordinate, low, high) in enumerate(bounds):
        inner = {b[0] for b in bounds[: position + 1]}
        used = (low.free_symbols | high.free_symbols) & inner
        if used:
            bad = ", ".join(sorted(s.name for s in used))
            raise r.error(p + ("bounds", coordinate.name),
                          f"the bounds of {coordinate.name} use {bad}, which is integrated before or with it",
                          hint="list the innermost integral first; a bound may use only coordinates listed after it")
    return m.Region(coordinates=system, bounds=tuple(bounds))


def _frames(r: FieldReader) -> tuple[m.Frame, ...]:
    p = ("frames",)
    if not isinstance(r.get(p), dict):
        raise r.error(p, "expected a mapping frame name: frame", hint='e.g. frames: {"1": {origin: [0, 0, 0]}}')
    frames = []
    for key in r.get(p):
        fp = p + (key,)
        r.mapping(fp, ("origin", "R", "p_com"))
        has_origin, has_p = r.has(fp + ("origin",)), r.has(fp + ("p_com",))
        if has_origin == has_p:
            raise r.error(fp, "give either 'origin' or 'p_com'",
                          hint="origin: the frame's origin in shape coordinates; p_com: the centre of mass seen from the frame")
        R = r.matrix(fp + ("R",)) if r.has(fp + ("R",)) else sp.ImmutableMatrix(sp.eye(3))
        _check_rotation(r, fp + ("R",), R)
        origin = r.vector(fp + ("origin",)) if has_origin else None
        p_com = r.vector(fp + ("p_com",)) if has_p else None
        frames.append(m.Frame(name=str(key), R=R, origin=origin, p_com=p_com))
    return tuple(frames)


def _check_rotation(r: FieldReader, path: tuple, R: sp.ImmutableMatrix) -> None:
    if R.free_symbols:
        return
    if sp.simplify(R * R.T - sp.eye(3)) != sp.zeros(3) or sp.simplify(R.det() - 1) != 0:
        raise r.error(path, "is not a rotation matrix (R R^T = 1 and det R = +1)",
                      hint="each row and column is a unit vector; swap a sign to make det R = +1")


def _units(r: FieldReader) -> dict[str, str]:
    p = ("units",)
    units = r.mapping(p, ("length", "mass"))
    result = {}
    for kind in units:
        text = r.string(p + (kind,))
        try:
            _, dimension = parse_unit(text)
        except ExpressionError as error:
            raise r.error(p + (kind,), str(error), hint="e.g. length: mm, mass: g") from None
        if dimension != DIMENSIONS[kind]:
            raise r.error(p + (kind,), f"'{text}' is not a unit of {kind}")
        result[kind] = text
    return result


def _body_values(r: FieldReader, body: m.Body) -> dict[sp.Symbol, m.Quantity]:
    p = ("values",)
    values = r.get(p)
    if not isinstance(values, dict):
        raise r.error(p, "expected a mapping symbol: value", hint="e.g. values: {R: 100 mm}")
    known = _body_symbols(body)
    result = {}
    for name in values:
        vp = p + (name,)
        symbol = known.get(str(name))
        if symbol is None:
            raise r.error(vp, f"no symbol '{name}' in this body",
                          hint=f"symbols: {', '.join(sorted(known)) or 'none'}")
        raw = values[name]
        if isinstance(raw, bool) or not isinstance(raw, (int, float, str)):
            raise r.error(vp, "expected a number, optionally with a unit (e.g. 100 mm)")
        try:
            value, unit, si = parse_quantity(repr(raw) if isinstance(raw, float) else str(raw))
        except ExpressionError as error:
            raise r.error(vp, str(error), hint="write e.g. 100 mm or 2700 kg/m^3") from None
        result[symbol] = m.Quantity(value=value, unit=unit, si=si)
    return result


def _body_symbols(body: m.Body) -> dict[str, sp.Symbol]:
    exprs = [body.mass, body.density, *body.dimensions.values()]
    if body.region:
        for _, low, high in body.region.bounds:
            exprs += [low, high]
    coordinates = {b[0] for b in body.region.bounds} if body.region else set()
    names = {}
    for expr in exprs:
        if isinstance(expr, sp.Basic):
            names.update({s.name: s for s in expr.free_symbols if s not in coordinates})
    return names


# -- robots ----------------------------------------------------------------------------
def _robot_problem(r: FieldReader, roles: _SymbolRoles) -> m.RobotProblem:
    if not r.has(("robot",)):
        raise r.error((), "missing key 'robot'", hint="describe the robot: convention, links")
    want = _want(r, m.ROBOT_WANTS)
    robot = _robot(r, roles, needs_dynamics=bool(set(want) - {"kinematics", "jacobians"}))
    method = r.string(("method",), m.METHODS) if r.has(("method",)) else "newton-euler"
    values = _robot_values(r, robot) if r.has(("values",)) else {}
    return m.RobotProblem(robot=robot, method=method, want=want, values=values)


def _robot(r: FieldReader, roles: _SymbolRoles, needs_dynamics: bool) -> m.Robot:
    p = ("robot",)
    r.mapping(p, ("convention", "angles", "gravity", "links", "tool", "tool_wrench"),
              required=("links",))
    convention = r.string(p + ("convention",), ("modified", "standard")) \
        if r.has(p + ("convention",)) else "modified"
    angles = r.string(p + ("angles",), ("degrees", "radians")) if r.has(p + ("angles",)) else "degrees"
    rows = r.sequence(p + ("links",))
    if not rows:
        raise r.error(p + ("links",), "a robot needs at least one link")
    links = tuple(_link(r, p + ("links", i), i + 1, angles, roles, needs_dynamics) for i in range(len(rows)))
    names = [link.q.name for link in links]
    for i, name in enumerate(names):
        if names.index(name) != i:
            raise r.error(p + ("links", i, "q"), f"joint variable '{name}' is used by two joints")
    if r.has(p + ("gravity",)):
        gravity = r.vector(p + ("gravity",))
    else:
        gravity = sp.ImmutableMatrix([0, 0, -r.symbol("g")])
    for entry in gravity:
        coefficient, rest = entry.as_coeff_Mul()
        if isinstance(rest, sp.Symbol):
            roles.mark_positive(rest)
    tool = _tool(r, p + ("tool",), angles) if r.has(p + ("tool",)) else None
    if tool is not None:
        roles.mark_positive(tool.a, tool.d)
    force = moment = sp.ImmutableMatrix([0, 0, 0])
    if r.has(p + ("tool_wrench",)):
        wp = p + ("tool_wrench",)
        r.mapping(wp, ("f", "n"))
        if r.has(wp + ("f",)):
            force = r.vector(wp + ("f",))
        if r.has(wp + ("n",)):
            moment = r.vector(wp + ("n",))
    return m.Robot(convention=convention, links=links, gravity=gravity, tool=tool, angles=angles,
                   tool_force=force, tool_moment=moment)


def _angle(r: FieldReader, path: tuple, angles: str) -> sp.Expr:
    value = r.expression(path)
    if angles == "radians":
        return value
    if value.free_symbols:
        raise r.error(path, "with angles: degrees an angle must be a number",
                      hint="write the number of degrees, or set 'angles: radians' in robot")
    return value * sp.pi / 180  # the parser reads decimals exactly, so this stays exact


def _link(r: FieldReader, p: tuple, index: int, angles: str, roles: _SymbolRoles,
          needs_dynamics: bool) -> m.Link:
    row = r.mapping(p, _LINK_KEYS, required=("joint",))
    joint = r.string(p + ("joint",), ("revolute", "prismatic"))
    variable_field = "theta" if joint == "revolute" else "d"
    if variable_field in row:
        raise r.error(p + (variable_field,),
                      f"for a {joint} joint {variable_field} is the joint variable q (plus offset)",
                      hint=f"remove '{variable_field}'; name the variable with 'q' and shift it with 'offset'")
    q_name = r.string(p + ("q",)) if "q" in row else ("theta" if joint == "revolute" else "d") + str(index)
    q = r.expression(p + ("q",)) if "q" in row else r.symbol(q_name)
    if not isinstance(q, sp.Symbol):
        raise r.error(p + ("q",), "the joint variable must be a plain name", hint="e.g. q: theta2")
    roles.joint.add(q.name)
    zero = sp.Integer(0)
    alpha = _angle(r, p + ("alpha",), angles) if "alpha" in row else zero
    a = r.expression(p + ("a",)) if "a" in row else zero
    if joint == "revolute":
        offset = _angle(r, p + ("offset",), angles) if "offset" in row else zero
        d = r.expression(p + ("d",)) if "d" in row else zero
        theta = q + offset
        roles.mark_positive(d)
    else:
        offset = r.expression(p + ("offset",)) if "offset" in row else zero
        theta = _angle(r, p + ("theta",), angles) if "theta" in row else zero
        d = q + offset
    roles.mark_positive(a)
    for key in ("mass", "com", "inertia"):
        if needs_dynamics and key not in row:
            raise r.error(p, f"missing key '{key}'",
                          hint="dynamics needs mass, com and inertia of every link")
    mass = r.expression(p + ("mass",)) if "mass" in row else zero
    com = r.vector(p + ("com",)) if "com" in row else sp.ImmutableMatrix([0, 0, 0])
    inertia = _inertia(r, p + ("inertia",)) if "inertia" in row else sp.ImmutableMatrix(sp.zeros(3))
    roles.mark_positive(mass, *com, *inertia.diagonal())
    return m.Link(joint=joint, q=q, alpha=alpha, a=a, d=d, theta=theta, offset=offset, mass=mass,
                  com=com, inertia=inertia)


def _inertia(r: FieldReader, p: tuple) -> sp.ImmutableMatrix:
    value = r.get(p)
    hint = "give 3 values [Ixx, Iyy, Izz], 6 values [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] or a 3x3 matrix"
    if isinstance(value, list) and value and all(isinstance(v, list) for v in value):
        tensor = r.matrix(p)
        if tensor != tensor.T:
            raise r.error(p, "an inertia tensor must be symmetric", hint=hint)
        return tensor
    if not isinstance(value, list) or len(value) not in (3, 6):
        raise r.error(p, "wrong shape for an inertia", hint=hint)
    entries = [r.expression(p + (i,)) for i in range(len(value))]
    if len(entries) == 3:
        return sp.ImmutableMatrix(sp.diag(*entries))
    xx, yy, zz, xy, xz, yz = entries
    return sp.ImmutableMatrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


def _tool(r: FieldReader, p: tuple, angles: str) -> m.Tool:
    r.mapping(p, ("alpha", "a", "d", "theta"))
    zero = sp.Integer(0)
    return m.Tool(
        alpha=_angle(r, p + ("alpha",), angles) if r.has(p + ("alpha",)) else zero,
        a=r.expression(p + ("a",)) if r.has(p + ("a",)) else zero,
        d=r.expression(p + ("d",)) if r.has(p + ("d",)) else zero,
        theta=_angle(r, p + ("theta",), angles) if r.has(p + ("theta",)) else zero,
    )


def _robot_values(r: FieldReader, robot: m.Robot) -> dict[sp.Symbol, sp.Expr]:
    p = ("values",)
    values = r.get(p)
    if not isinstance(values, dict):
        raise r.error(p, "expected a mapping symbol: number", hint="e.g. values: {L1: 0.5, m1: 2}")
    known = set()
    for link in robot.links:
        for part in (link.alpha, link.a, link.d, link.theta, link.mass, link.com, link.inertia):
            known |= {s.name for s in part.free_symbols}
    for part in (robot.gravity, robot.tool_force, robot.tool_moment):
        known |= {s.name for s in part.free_symbols}
    if robot.tool:
        for part in (robot.tool.alpha, robot.tool.a, robot.tool.d, robot.tool.theta):
            known |= {s.name for s in part.free_symbols}
    known -= {link.q.name for link in robot.links}
    result = {}
    for name in values:
        vp = p + (name,)
        if str(name) not in known:
            raise r.error(vp, f"no parameter '{name}' in this robot",
                          hint=f"parameters: {', '.join(sorted(known)) or 'none'} (joint variables stay symbolic)")
        value = r.expression(vp)
        if value.free_symbols:
            raise r.error(vp, "a value must be a number", hint="e.g. 0.5 or 9.81")
        result[r.symbol(str(name))] = value
    return result
