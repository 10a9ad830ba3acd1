"""Mass, centre of mass and inertia by integration, against textbook closed forms.

The closed forms are those of any dynamics text (e.g. Beer & Johnston, Appendix B), written
out independently here; robodyn integrates over the region of each shape.
"""

import sympy as sp
import pytest

from robodyn.solvers.bodies.integrals import integrate_body, region_of, partial_integral
from robodyn.solvers.exercise.model import Body, Region

m, R, Ri, Ro, h, L, a, b, c, rho = sp.symbols("m R R_i R_o h L a b c rho", positive=True)
x, y, z = sp.symbols("x y z", real=True)
r, phi, theta = sp.symbols("r phi theta", real=True)


def tensor_over_mass(body):
    result = integrate_body(body, rho)
    return result, sp.simplify(result.inertia_com / result.mass)


def test_cuboid_tensor_at_centre_is_diag_of_edge_squares_over_12():
    result, per_mass = tensor_over_mass(Body("cuboid", {"x": a, "y": b, "z": c}, density=rho))
    assert sp.simplify(result.mass - rho * a * b * c) == 0
    assert result.center == sp.zeros(3, 1)
    expected = sp.diag((b**2 + c**2) / 12, (a**2 + c**2) / 12, (a**2 + b**2) / 12)
    assert sp.simplify(per_mass - expected) == sp.zeros(3)


def test_solid_cylinder_tensor():
    result, per_mass = tensor_over_mass(Body("cylinder", {"radius": R, "height": h}, density=rho))
    assert sp.simplify(result.mass - rho * sp.pi * R**2 * h) == 0
    expected = sp.diag(R**2 / 4 + h**2 / 12, R**2 / 4 + h**2 / 12, R**2 / 2)
    assert sp.simplify(per_mass - expected) == sp.zeros(3)


def test_thick_tube_tensor():
    result, per_mass = tensor_over_mass(Body("tube", {"inner_radius": Ri, "outer_radius": Ro, "height": h},
                                             density=rho))
    assert sp.simplify(result.mass - rho * sp.pi * (Ro**2 - Ri**2) * h) == 0
    transverse = (Ro**2 + Ri**2) / 4 + h**2 / 12
    expected = sp.diag(transverse, transverse, (Ro**2 + Ri**2) / 2)
    assert sp.simplify(per_mass - expected) == sp.zeros(3)


def test_cone_centre_of_mass_is_a_quarter_of_the_height_from_the_base():
    result, per_mass = tensor_over_mass(Body("cone", {"radius": R, "height": h}, density=rho))
    assert sp.simplify(result.mass - rho * sp.pi * R**2 * h / 3) == 0
    assert result.center == sp.ImmutableMatrix([0, 0, h / 4])
    # Beer & Johnston: about the centroid, I_xx = 3/20 m R^2 + 3/80 m h^2, I_zz = 3/10 m R^2
    transverse = sp.Rational(3, 20) * R**2 + sp.Rational(3, 80) * h**2
    assert sp.simplify(per_mass - sp.diag(transverse, transverse, sp.Rational(3, 10) * R**2)) == sp.zeros(3)


def test_cone_disc_element_is_the_integral_left_after_the_inner_ones():
    region = region_of(Body("cone", {"radius": R, "height": h}, density=rho))
    disc = partial_integral(region, z * rho)
    # the seed's Solución 9: z_c V = ∫_0^h z π r(z)^2 dz with r = R (h - z) / h
    assert disc.limits == ((z, 0, h),)
    assert sp.simplify(disc.function - rho * z * sp.pi * (R * (h - z) / h) ** 2) == 0


def test_solid_sphere_tensor_is_two_fifths_m_r_squared():
    result, per_mass = tensor_over_mass(Body("sphere", {"radius": R}, density=rho))
    assert sp.simplify(result.mass - rho * sp.Rational(4, 3) * sp.pi * R**3) == 0
    assert sp.simplify(per_mass - sp.Rational(2, 5) * R**2 * sp.eye(3)) == sp.zeros(3)


def test_slender_rod_has_no_inertia_about_its_axis():
    lam = sp.Symbol("lambda", positive=True)
    result = integrate_body(Body("rod", {"length": L}, density=lam), lam)
    assert sp.simplify(result.mass - lam * L) == 0
    per_mass = sp.simplify(result.inertia_com / result.mass)
    assert per_mass == sp.diag(L**2 / 12, L**2 / 12, 0)


def test_custom_cylindrical_region_equals_the_cone_primitive():
    cone = integrate_body(Body("cone", {"radius": R, "height": h}, density=rho), rho)
    region = Region("cylindrical", ((r, 0, R * (1 - z / h)), (phi, 0, 2 * sp.pi), (z, 0, h)))
    custom = integrate_body(Body("custom", density=rho, region=region), rho)
    assert sp.simplify(custom.mass - cone.mass) == 0
    assert custom.center == cone.center
    assert sp.simplify(custom.inertia_com - cone.inertia_com) == sp.zeros(3)


def test_custom_cartesian_box_with_corner_origin_has_products_of_inertia_at_the_corner_only():
    # a box [0, a] x [0, b] x [0, c]: centre at (a/2, b/2, c/2); about it, no products
    region = Region("cartesian", ((x, 0, a), (y, 0, b), (z, 0, c)))
    box = integrate_body(Body("custom", density=rho, region=region), rho)
    assert box.center == sp.ImmutableMatrix([a / 2, b / 2, c / 2])
    per_mass = sp.simplify(box.inertia_com / box.mass)
    assert per_mass == sp.diag((b**2 + c**2) / 12, (a**2 + c**2) / 12, (a**2 + b**2) / 12)


def test_hemisphere_with_variable_density_in_spherical_coordinates():
    # density rho0 * (r / R): mass = ∫ rho0 r/R r^2 sin(theta) = rho0 pi R^3 / 2 over a hemisphere
    rho0 = sp.Symbol("rho0", positive=True)
    region = Region("spherical", ((r, 0, R), (theta, 0, sp.pi / 2), (phi, 0, 2 * sp.pi)))
    result = integrate_body(Body("custom", density=rho0 * r / R, region=region), rho0 * r / R)
    assert sp.simplify(result.mass - rho0 * sp.pi * R**3 / 2) == 0
    # z_c = (1/m) ∫ r cos(theta) rho0 r/R dV = (rho0/R) 2π R^5/5 * 1/2 / m = 2R/5
    assert sp.simplify(result.center[2] - sp.Rational(2, 5) * R) == 0
    assert result.center[0] == 0 and result.center[1] == 0


@pytest.mark.parametrize("shape,dims", [("cylinder", {"radius": R, "height": h}),
                                        ("cuboid", {"x": a, "y": b, "z": c})])
def test_tensor_is_symmetric_and_positive_on_the_diagonal(shape, dims):
    result = integrate_body(Body(shape, dims, density=rho), rho)
    assert result.inertia_com == result.inertia_com.T
    assert all(entry.is_positive for entry in result.inertia_com.diagonal())
