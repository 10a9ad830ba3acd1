"""Mass, centre of mass and inertia tensor of a rigid body by integration.

Every shape, primitive or custom, becomes a :class:`Region` of integration in cartesian,
cylindrical or spherical coordinates (or a line, for a slender rod), so the steps show the
integral set-up as a textbook does, never a table lookup.

>>> import sympy as sp
>>> R, h, rho = sp.symbols("R h rho", positive=True)
>>> cone = region_of(Body(shape="cone", dimensions={"radius": R, "height": h}, density=rho))
>>> integrate_over(cone, rho)
pi*R**2*h*rho/3
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from robodyn.solvers.bodies.definite import definite_integral
from robodyn.solvers.bodies.tidy import tidy
from robodyn.solvers.exercise.model import Body, Region

__all__ = ["COORDINATES", "region_of", "position", "volume_element", "integral", "integrate_over",
           "partial_integral", "INERTIA_ENTRIES", "inertia_integrand", "BodyIntegrals",
           "integrate_body"]


def _coordinate(name: str) -> sp.Symbol:
    return sp.Symbol(name, real=True)


COORDINATES = {
    "cartesian": tuple(_coordinate(n) for n in ("x", "y", "z")),
    "cylindrical": tuple(_coordinate(n) for n in ("r", "phi", "z")),
    "spherical": tuple(_coordinate(n) for n in ("r", "theta", "phi")),
    "line": (_coordinate("z"),),
}

#: (row, column) of each independent entry of the tensor, 0-based
INERTIA_ENTRIES = {"xx": (0, 0), "yy": (1, 1), "zz": (2, 2), "xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}


def region_of(body: Body) -> Region:
    """The integration region of a body, innermost integral first."""
    if body.shape == "custom":
        assert body.region is not None
        return body.region
    dims = body.dimensions
    x, y, z = COORDINATES["cartesian"]
    r, phi, zc = COORDINATES["cylindrical"]
    full_turn = (phi, sp.Integer(0), 2 * sp.pi)
    if body.shape == "cuboid":
        return Region("cartesian", tuple((c, -dims[n] / 2, dims[n] / 2) for c, n in zip((x, y, z), "xyz")))
    if body.shape == "cylinder":
        h = dims["height"]
        return Region("cylindrical", ((r, sp.Integer(0), dims["radius"]), full_turn, (zc, -h / 2, h / 2)))
    if body.shape == "tube":
        h = dims["height"]
        return Region("cylindrical", ((r, dims["inner_radius"], dims["outer_radius"]), full_turn,
                                      (zc, -h / 2, h / 2)))
    if body.shape == "cone":
        R, h = dims["radius"], dims["height"]
        return Region("cylindrical", ((r, sp.Integer(0), R * (1 - zc / h)), full_turn, (zc, sp.Integer(0), h)))
    if body.shape == "sphere":
        rs, theta, phis = COORDINATES["spherical"]
        return Region("spherical", ((rs, sp.Integer(0), dims["radius"]), (theta, sp.Integer(0), sp.pi),
                                    (phis, sp.Integer(0), 2 * sp.pi)))
    if body.shape == "rod":
        length = dims["length"]
        return Region("line", ((zc, -length / 2, length / 2),))  # type: ignore[arg-type]
    raise ValueError(f"unknown shape {body.shape}")


def position(region: Region) -> sp.ImmutableMatrix:
    """Cartesian (x, y, z) of a point of the region in its own coordinates."""
    names = {b[0].name: b[0] for b in region.bounds}
    if region.coordinates == "cartesian":
        return sp.ImmutableMatrix([names["x"], names["y"], names["z"]])
    if region.coordinates == "cylindrical":
        r, phi, z = names["r"], names["phi"], names["z"]
        return sp.ImmutableMatrix([r * sp.cos(phi), r * sp.sin(phi), z])
    if region.coordinates == "spherical":
        r, theta, phi = names["r"], names["theta"], names["phi"]
        return sp.ImmutableMatrix([r * sp.sin(theta) * sp.cos(phi), r * sp.sin(theta) * sp.sin(phi),
                                   r * sp.cos(theta)])
    return sp.ImmutableMatrix([0, 0, names["z"]])  # a slender rod along z


def volume_element(region: Region) -> sp.Expr:
    """The Jacobian of dV in the region's coordinates (1, r, r^2 sin(theta); 1 for a line)."""
    names = {b[0].name: b[0] for b in region.bounds}
    if region.coordinates == "cylindrical":
        return names["r"]
    if region.coordinates == "spherical":
        return names["r"] ** 2 * sp.sin(names["theta"])
    return sp.Integer(1)


def integral(region: Region, integrand: sp.Expr) -> sp.Integral:
    """The unevaluated integral of ``integrand`` (times the volume element) over the region."""
    return sp.Integral(integrand * volume_element(region), *region.bounds)


def integrate_over(region: Region, integrand: sp.Expr) -> sp.Expr:
    """Evaluate the integral of ``integrand`` dV over the region."""
    expr = _integrated(region.bounds, integrand * volume_element(region))[-1]
    return tidy(sp.simplify(expr)) if expr.has(sp.sin, sp.cos) else tidy(expr)


def partial_integral(region: Region, integrand: sp.Expr) -> sp.Integral | None:
    """The integral with all but the outermost coordinate done (the textbook's disc or slice
    element: for the cone, ``Integral(pi R^2 (1 - z/h)^2 rho z, (z, 0, h))``); None for one
    coordinate."""
    if len(region.bounds) < 2:
        return None
    expr = _integrated(region.bounds, integrand * volume_element(region))[-2]
    # a rational function needs no simplify before factor (factor is its canonical form)
    return sp.Integral(sp.factor(_simplified(expr)), region.bounds[-1])


@lru_cache(maxsize=128)
def _integrated(bounds: tuple, expr: sp.Expr) -> tuple[sp.Expr, ...]:
    """The integrand after each bound, innermost first: the steps and the value share them."""
    stages = []
    for bound in bounds:
        expr = definite_integral(expr, bound)
        stages.append(expr)
    return tuple(stages)


def _simplified(expr: sp.Expr) -> sp.Expr:
    return expr if _is_rational_function(expr) else sp.simplify(expr)


def _is_rational_function(expr: sp.Expr) -> bool:
    """Sums, products and integer powers of symbols and numbers (pi counts as a symbol)."""
    return all(isinstance(node, (sp.Add, sp.Mul, sp.Symbol, sp.Number, sp.NumberSymbol))
               or (isinstance(node, sp.Pow) and node.exp.is_Integer)
               for node in sp.preorder_traversal(expr))


def inertia_integrand(p: sp.ImmutableMatrix, entry: str) -> sp.Expr:
    """The integrand of one tensor entry for a point ``p`` relative to the reference point:
    I_xx = ∫(y²+z²) dm, I_xy = -∫ x y dm, ..."""
    i, j = INERTIA_ENTRIES[entry]
    if i == j:
        return sum(p[k] ** 2 for k in range(3) if k != i)
    return -p[i] * p[j]


@dataclass(frozen=True)
class BodyIntegrals:
    """The results of integrating a body with its density field ``density``."""

    region: Region
    mass: sp.Expr                    # ∫ rho dV
    center: sp.ImmutableMatrix       # p_C in shape coordinates
    inertia_com: sp.ImmutableMatrix  # I^C, axes of the shape


def integrate_body(body: Body, density: sp.Expr) -> BodyIntegrals:
    """Mass, centre of mass and the tensor about it, with ``density`` as the density
    (a line density for a rod)."""
    region = region_of(body)
    p = position(region)
    mass = integrate_over(region, density)
    center = sp.ImmutableMatrix([sp.factor(integrate_over(region, p[k] * density) / mass) for k in range(3)])
    relative = p - center
    tensor = sp.zeros(3)
    for entry, (i, j) in INERTIA_ENTRIES.items():
        value = integrate_over(region, inertia_integrand(relative, entry) * density)
        tensor[i, j] = tensor[j, i] = value
    return BodyIntegrals(region=region, mass=mass, center=center,
                         inertia_com=sp.ImmutableMatrix(tensor))
