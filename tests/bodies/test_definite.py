"""The term-by-term definite integral against sympy's ``integrate`` and textbook closed forms.

Each exact rule (powers of the coordinate, whole turns of sines and cosines) and the fallback
(any other factor goes to sympy's ``integrate``) is checked on its own, then whole bodies:
the cone, prism, cylinder and sphere of any dynamics text, and custom regions with bounds that are
not polynomials or densities that are not polynomials.
"""

import pytest
import sympy as sp

from robodyn.solvers.bodies import definite
from robodyn.solvers.bodies.definite import definite_integral
from robodyn.solvers.bodies.integrals import integrate_body, integrate_over, partial_integral
from robodyn.solvers.exercise.model import Body, Region

R, h, a, b, c, k, rho = sp.symbols("R h a b c k rho", positive=True)
x, y, z = sp.symbols("x y z", real=True)
r, phi, theta = sp.symbols("r phi theta", real=True)


def same(left, right) -> bool:
    return sp.simplify(left - right) == 0


@pytest.mark.parametrize("integrand, bound", [
    (7 * r**3 - 2 * r + 5, (r, 0, R)),
    (rho * r * (r**2 + z**2), (r, 0, R * (1 - z / h))),     # the cone's radius, a bound in z
    (x**4 * y - 3 * x * y**2, (x, -a / 2, a / 2)),
    (r**2 * z, (r, R - h, R + h)),
    (z**2 * y, (z, sp.sqrt(R**2 - x**2), 2 * R)),           # a bound that is not a polynomial
])
def test_powers_of_the_coordinate_match_sympy(integrand, bound):
    assert same(definite_integral(integrand, bound), sp.integrate(integrand, bound))


@pytest.mark.parametrize("p, q", [(0, 0), (1, 0), (0, 1), (2, 0), (0, 2), (1, 1), (2, 2), (3, 1),
                                  (4, 0), (4, 2), (3, 3)])
def test_whole_turns_of_sines_and_cosines_follow_wallis(p, q):
    integrand = r**2 * sp.cos(phi) ** p * sp.sin(phi) ** q
    for bound in ((phi, 0, 2 * sp.pi), (phi, -sp.pi, sp.pi)):
        assert same(definite_integral(integrand, bound), sp.integrate(integrand, bound))
    # the textbook values of the common ones
    wallis = {(0, 0): 2 * sp.pi, (2, 0): sp.pi, (0, 2): sp.pi, (2, 2): sp.pi / 4, (1, 1): 0}
    if (p, q) in wallis:
        assert definite_integral(sp.cos(phi) ** p * sp.sin(phi) ** q, (phi, 0, 2 * sp.pi)) == wallis[(p, q)]


def test_half_and_quarter_turns_are_exactly_sympys():
    for p in range(6):
        for q in range(6):
            integrand = sp.cos(theta) ** p * sp.sin(theta) ** q
            for bound in ((theta, 0, sp.pi / 2), (theta, 0, sp.pi)):
                assert definite_integral(integrand, bound) == sp.integrate(integrand, bound), (p, q, bound)
    # a sphere's theta: ∫_0^pi sin^3 = 4/3; a hemisphere's: ∫_0^(pi/2) cos sin = 1/2
    assert definite_integral(sp.sin(theta) ** 3, (theta, 0, sp.pi)) == sp.Rational(4, 3)
    assert definite_integral(sp.sin(theta) * sp.cos(theta), (theta, 0, sp.pi / 2)) == sp.Rational(1, 2)


@pytest.mark.parametrize("integrand, bound", [
    (r**3 * sp.sin(theta) * sp.cos(theta) ** 2, (theta, 0, sp.pi / 3)),   # a cap: no rule
    (sp.cos(phi) ** 2, (phi, sp.pi / 4, sp.pi / 2)),
    (k * sp.exp(-z / h) * z, (z, 0, h)),                                  # not a polynomial
    (sp.cos(2 * phi) ** 2, (phi, 0, 2 * sp.pi)),                          # another angle
    (r * sp.sqrt(1 + r), (r, 0, 3)),
])
def test_other_factors_fall_back_to_sympy(integrand, bound):
    definite._integrated.cache_clear()
    value = definite_integral(integrand, bound)
    assert definite._integrated.cache_info().misses >= 1       # sympy's integrate did it
    assert same(value, sp.integrate(integrand, bound))


def test_the_fallback_integrates_each_factor_once():
    definite._integrated.cache_clear()
    integrand = (a + b) * z * sp.exp(z) + c * z * sp.exp(z) + 3 * z * sp.exp(z) + z**2
    assert same(definite_integral(integrand, (z, 0, 1)), sp.integrate(integrand, (z, 0, 1)))
    assert definite._integrated.cache_info().misses == 1


def test_a_cone_by_discs_is_a_third_of_its_cylinder():
    cone = Region("cylindrical", ((r, 0, R * (1 - z / h)), (phi, 0, 2 * sp.pi), (z, 0, h)))
    assert integrate_over(cone, rho) == sp.pi * R**2 * h * rho / 3
    # first moment: z_c = h/4 (Beer & Johnston, Appendix B)
    assert same(integrate_over(cone, z * rho) / integrate_over(cone, rho), h / 4)
    # about its axis, I_zz = 3/10 m R^2
    assert same(integrate_over(cone, r**2 * rho), sp.Rational(3, 10) * (sp.pi * R**2 * h * rho / 3) * R**2)
    disc = partial_integral(cone, z * rho)
    assert same(disc.function, sp.pi * rho * z * (R * (1 - z / h)) ** 2)


def test_a_prism_and_a_cylinder_against_their_closed_forms():
    prism = integrate_body(Body("cuboid", {"x": a, "y": b, "z": c}, density=rho), rho)
    m = rho * a * b * c
    assert prism.mass == m
    assert prism.inertia_com == sp.diag(m * (b**2 + c**2) / 12, m * (a**2 + c**2) / 12,
                                        m * (a**2 + b**2) / 12)
    cylinder = integrate_body(Body("cylinder", {"radius": R, "height": h}, density=rho), rho)
    m = rho * sp.pi * R**2 * h
    assert same(cylinder.mass, m)
    transverse = m * (3 * R**2 + h**2) / 12
    assert sp.simplify(cylinder.inertia_com - sp.diag(transverse, transverse, m * R**2 / 2)) == sp.zeros(3)


def test_a_sphere_and_a_hemisphere_against_their_closed_forms():
    sphere = Region("spherical", ((r, 0, R), (theta, 0, sp.pi), (phi, 0, 2 * sp.pi)))
    m = sp.Rational(4, 3) * sp.pi * R**3 * rho
    assert integrate_over(sphere, rho) == m
    assert same(integrate_over(sphere, r**2 * sp.sin(theta) ** 2 * rho), sp.Rational(2, 5) * m * R**2)
    hemisphere = Region("spherical", ((r, 0, R), (theta, 0, sp.pi / 2), (phi, 0, 2 * sp.pi)))
    # its centre of mass is 3R/8 above the flat face (Beer & Johnston, Appendix B)
    assert same(integrate_over(hemisphere, r * sp.cos(theta)) / integrate_over(hemisphere, 1), 3 * R / 8)


def test_custom_regions_with_a_quarter_disc_and_a_density_field():
    # a quarter of a cylinder: the phi integral is a quarter turn
    quarter = Region("cylindrical", ((r, 0, R), (phi, 0, sp.pi / 2), (z, 0, h)))   # a quarter turn
    assert same(integrate_over(quarter, x_of := r * sp.cos(phi)), sp.integrate(
        x_of * r, (r, 0, R), (phi, 0, sp.pi / 2), (z, 0, h)))
    assert same(integrate_over(quarter, r * sp.cos(phi)) / integrate_over(quarter, 1), 4 * R / (3 * sp.pi))
    # a quarter disc in cartesian coordinates, bounded by y = sqrt(R^2 - x^2)
    disc = Region("cartesian", ((y, 0, sp.sqrt(R**2 - x**2)), (x, 0, R), (z, 0, c)))
    assert same(integrate_over(disc, rho), sp.pi * R**2 * c * rho / 4)
    # an exponential density over a cylinder: m = k pi R^2 h (1 - 1/e)
    cylinder = Region("cylindrical", ((r, 0, R), (phi, 0, 2 * sp.pi), (z, 0, h)))
    assert same(integrate_over(cylinder, k * sp.exp(-z / h)), k * sp.pi * R**2 * h * (1 - sp.exp(-1)))
    # a spherical cap shell with density k r, against sympy's integrate of the whole integrand
    cap = Region("spherical", ((r, a, b), (theta, 0, sp.pi / 3), (phi, 0, 2 * sp.pi)))
    integrand = k * r * (r * sp.cos(theta)) * r**2 * sp.sin(theta)
    assert same(integrate_over(cap, k * r * r * sp.cos(theta)), sp.integrate(integrand, *cap.bounds))
