"""The exercise model: frozen records built by :mod:`robodyn.solvers.exercise.loader`.

Every quantity is a sympy object (``ImmutableMatrix`` for vectors and matrices), already
checked for shape. Angles are radians here, whatever unit the file used.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any, Literal, Mapping, Union

import sympy as sp

from robodyn.solvers.pickling import reduce_frozen

__all__ = [
    "Text", "ConceptProblem", "Frame", "Region", "Body", "Part", "Quantity", "BodyProblem",
    "Link", "Friction", "Motor", "Tool", "Robot", "RobotState", "RobotProblem", "Exercise", "Problem",
    "SHAPES", "PART_SHAPES", "BODY_WANTS", "ROBOT_WANTS", "METHODS", "Grading", "PARTIAL_CREDITS",
    "FOLLOW_THROUGH_RELATIONS", "FigureName", "FigureReference",
]

SHAPES = ("cuboid", "cylinder", "tube", "cone", "sphere", "rod", "custom", "point", "composite")
PART_SHAPES = SHAPES[:-1]                         # a part is anything but a composite
BODY_WANTS = ("mass", "center_of_mass", "inertia_com", "inertia")
ROBOT_WANTS = ("kinematics", "jacobians", "energies", "dynamics", "matrices", "skew_symmetry")
METHODS = ("newton-euler", "euler-lagrange", "both")
PARTIAL_CREDITS = ("terms", "entries", "none")

# result -> the results it can be recomputed from (the default follow-through chain of each
# kind; an exercise's ``depends`` keeps a subset). The formulas are in solvers/checking/follow_through.py.
FOLLOW_THROUGH_RELATIONS: Mapping[str, Mapping[str, tuple[str, ...]]] = MappingProxyType({
    "body": MappingProxyType({
        "inertia_com": ("center_of_mass",),
        "center_of_mass_in": ("center_of_mass",),
        "inertia": ("mass", "center_of_mass", "inertia_com"),
    }),
    "robot": MappingProxyType({
        "M": ("kinetic_energy",),
        "G": ("potential_energy",),
        "lagrangian": ("kinetic_energy", "potential_energy"),
        "C": ("M",),
        "Mdot": ("M",),
        "tau": ("M", "C", "G"),   # + the key's tool_wrench_torque, friction, M_motor q̈
    }),
})


@dataclass(frozen=True)
class Text:
    """A text in Spanish and/or English; ``get`` falls back to the other language."""

    es: str | None = None
    en: str | None = None

    def get(self, lang: str) -> str:
        primary = self.es if lang == "es" else self.en
        return primary if primary is not None else (self.en if lang == "es" else self.es) or ""


@dataclass(frozen=True)
class ConceptProblem:
    answer: Text
    keywords: tuple[str, ...] = ()


@dataclass(frozen=True)
class Frame:
    """A frame where the inertia tensor is wanted.

    ``R`` is R_C^F (shape axes -> frame axes). Exactly one of ``origin`` (F's origin in shape
    coordinates: x_F = R (x - origin)) and ``p_com`` (p_C^F, the centre of mass seen from F)
    is set.
    """

    name: str
    R: sp.ImmutableMatrix
    origin: sp.ImmutableMatrix | None = None
    p_com: sp.ImmutableMatrix | None = None
    reading: Literal["exact", "rounded", "floats"] = "exact"   # how a numeric R of decimals was read


@dataclass(frozen=True)
class Region:
    """An integration region: ``bounds`` innermost first, as (coordinate, lower, upper)."""

    coordinates: Literal["cartesian", "cylindrical", "spherical"]
    bounds: tuple[tuple[sp.Symbol, sp.Expr, sp.Expr], ...]


@dataclass(frozen=True)
class Body:
    """A rigid body: a primitive shape with ``dimensions``, a ``custom`` region, a ``point``
    mass, or a ``composite`` of ``parts``."""

    shape: str
    dimensions: Mapping[str, sp.Expr] = field(default_factory=dict)
    mass: sp.Expr | None = None
    density: sp.Expr | None = None
    region: Region | None = None
    parts: tuple["Part", ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "dimensions", MappingProxyType(dict(self.dimensions)))

    __reduce__ = reduce_frozen   # MappingProxyType does not pickle


@dataclass(frozen=True)
class Part:
    """One part of a composite body: a body (any shape but composite) placed in the
    composite's frame. Its points are x = position + attitude x_part; ``position`` is where
    the part's own origin (its shape frame's) sits; ``attitude``'s columns are its axes.
    A removed part (a hole, a pocket) is subtracted."""

    name: str
    body: Body
    position: sp.ImmutableMatrix
    attitude: sp.ImmutableMatrix
    remove: bool = False
    reading: Literal["exact", "rounded", "floats"] = "exact"   # how a numeric R of decimals was read


@dataclass(frozen=True)
class Quantity:
    """A number with a unit as written in ``values`` (``100 mm``); ``si`` is its SI value."""

    value: sp.Expr
    unit: str
    si: sp.Expr


@dataclass(frozen=True)
class BodyProblem:
    body: Body
    frames: tuple[Frame, ...] = ()
    want: tuple[str, ...] = BODY_WANTS
    values: Mapping[sp.Symbol, Quantity] = field(default_factory=dict)
    units: Mapping[str, str] = field(default_factory=dict)   # {"length": "mm", "mass": "g"}

    def __post_init__(self) -> None:
        object.__setattr__(self, "values", MappingProxyType(dict(self.values)))
        object.__setattr__(self, "units", MappingProxyType(dict(self.units)))

    __reduce__ = reduce_frozen   # MappingProxyType does not pickle


@dataclass(frozen=True)
class Friction:
    """Joint friction τ_f = b q̇ + f_c sgn(q̇): ``viscous`` b, ``coulomb`` f_c (both ≥ 0)."""

    viscous: sp.Expr = sp.S.Zero
    coulomb: sp.Expr = sp.S.Zero


@dataclass(frozen=True)
class Motor:
    """A joint's drive: rotor ``inertia`` I_m and gear ``ratio`` n (rotor turns per joint
    turn); the rotor adds n² I_m (the armature) to M_ii."""

    inertia: sp.Expr
    ratio: sp.Expr = sp.S.One


@dataclass(frozen=True)
class Link:
    """One row of the DH table, with the link's inertial data.

    ``theta`` and ``d`` are complete: for a revolute joint ``theta = q + offset``; for a
    prismatic one ``d = q + offset``. In the modified convention ``alpha`` and ``a`` are
    Craig's alpha_{i-1}, a_{i-1}; in the standard one they are alpha_i, a_i.
    ``com`` is the centre of mass in the link's own frame; ``inertia`` is the 3x3 tensor
    about the centre of mass with axes parallel to the link frame (zero for a point mass).
    ``friction`` and ``motor`` are the drive-train terms of joint i (None: none).
    """

    joint: Literal["revolute", "prismatic"]
    q: sp.Symbol
    alpha: sp.Expr
    a: sp.Expr
    d: sp.Expr
    theta: sp.Expr
    offset: sp.Expr
    mass: sp.Expr
    com: sp.ImmutableMatrix
    inertia: sp.ImmutableMatrix
    friction: Friction | None = None
    motor: Motor | None = None

    @property
    def qd(self) -> sp.Symbol:
        return sp.Symbol(f"{self.q.name}_dot", real=True)

    @property
    def qdd(self) -> sp.Symbol:
        return sp.Symbol(f"{self.q.name}_ddot", real=True)


@dataclass(frozen=True)
class Tool:
    alpha: sp.Expr
    a: sp.Expr
    d: sp.Expr
    theta: sp.Expr


@dataclass(frozen=True)
class Robot:
    convention: Literal["modified", "standard"]
    links: tuple[Link, ...]
    gravity: sp.ImmutableMatrix                      # gravitational acceleration, base frame
    tool: Tool | None = None
    tool_force: sp.ImmutableMatrix = sp.ImmutableMatrix([0, 0, 0])   # f_{N+1}, tool frame
    tool_moment: sp.ImmutableMatrix = sp.ImmutableMatrix([0, 0, 0])  # n_{N+1}, tool frame
    angles: Literal["degrees", "radians"] = "radians"   # how the file wrote them (for display)

    @property
    def q(self) -> tuple[sp.Symbol, ...]:
        return tuple(link.q for link in self.links)

    @property
    def qd(self) -> tuple[sp.Symbol, ...]:
        return tuple(link.qd for link in self.links)

    @property
    def qdd(self) -> tuple[sp.Symbol, ...]:
        return tuple(link.qdd for link in self.links)

    @property
    def has_wrench(self) -> bool:
        return any(e != 0 for e in (*self.tool_force, *self.tool_moment))

    @property
    def has_friction(self) -> bool:
        return any(link.friction is not None for link in self.links)

    @property
    def has_motor(self) -> bool:
        return any(link.motor is not None for link in self.links)


@dataclass(frozen=True)
class RobotState:
    """A joint state in SI (radians or metres, per second, per second squared), exact."""

    q: tuple[sp.Expr, ...]
    qd: tuple[sp.Expr, ...]
    qdd: tuple[sp.Expr, ...]


@dataclass(frozen=True)
class RobotProblem:
    """``values`` are SI (exact) whatever unit the file wrote; ``state`` needs every
    parameter fixed by ``values``."""

    robot: Robot
    method: Literal["newton-euler", "euler-lagrange", "both"] = "newton-euler"
    want: tuple[str, ...] = ROBOT_WANTS
    values: Mapping[sp.Symbol, sp.Expr] = field(default_factory=dict)
    state: RobotState | None = None
    units: Mapping[str, str] = field(default_factory=dict)   # {"length": "mm", "torque": "N*mm"}

    def __post_init__(self) -> None:
        object.__setattr__(self, "values", MappingProxyType(dict(self.values)))
        object.__setattr__(self, "units", MappingProxyType(dict(self.units)))

    __reduce__ = reduce_frozen   # MappingProxyType does not pickle


Problem = Union[ConceptProblem, BodyProblem, RobotProblem]


@dataclass(frozen=True)
class Grading:
    """How an exercise's answers are graded (see :mod:`~robodyn.solvers.exercise.grading_policy`)."""

    points: Mapping[str, float] = field(default_factory=dict)
    partial: Literal["terms", "entries", "none"] = "terms"
    follow_through: float = 1.0
    depends: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    tolerance: float | None = None        # relative tolerance of the numeric.<path> items
    item_tolerances: Mapping[str, float] = field(default_factory=dict)   # numeric item path -> tolerance

    def __post_init__(self) -> None:
        object.__setattr__(self, "points", MappingProxyType(dict(self.points)))
        object.__setattr__(self, "depends", MappingProxyType(dict(self.depends)))
        object.__setattr__(self, "item_tolerances", MappingProxyType(dict(self.item_tolerances)))

    __reduce__ = reduce_frozen   # MappingProxyType does not pickle


@dataclass(frozen=True)
class FigureName:
    """An exercise's ``figure:`` key: the ``label`` statements cite as ``{fig:label}`` and an
    optional ``caption`` (the default names what is drawn); ``line`` locates the label."""

    label: str
    caption: Text | None = None
    line: int | None = None


@dataclass(frozen=True)
class FigureReference:
    """A ``{fig:label}`` in a statement: the ``key`` (``statement.es``) and ``line`` it is on."""

    label: str
    key: str
    line: int | None = None


@dataclass(frozen=True)
class Exercise:
    """One exercise file. ``kind`` is ``concept``, ``body`` or ``robot``."""

    id: str
    number: int | None
    title: Text
    statement: Text
    kind: Literal["concept", "body", "robot"]
    problem: Problem
    source: Path | None = None
    points: Mapping[str, float] = field(default_factory=dict)
    symbols: Mapping[str, sp.Symbol] = field(default_factory=dict)   # every name in the file
    grading: Grading = field(default_factory=Grading)
    figure: FigureName | None = None
    figure_references: tuple[FigureReference, ...] = ()
    variants: Any = None   # a solvers.variants.spec.VariantSpec: what varies per student (docs/variants.md)

    def __post_init__(self) -> None:
        object.__setattr__(self, "points", MappingProxyType(dict(self.points)))
        object.__setattr__(self, "symbols", MappingProxyType(dict(self.symbols)))

    __reduce__ = reduce_frozen   # MappingProxyType does not pickle
