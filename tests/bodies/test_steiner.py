"""Rotation and the parallel-axis theorem, both ways (the seed's exercise 8)."""

import sympy as sp

from robodyn.solvers.bodies.steiner import com_in_frame, steiner_term, tensor_at_com, tensor_in_frame

m, a, b, c, d = sp.symbols("m a b c d", positive=True)
I_prism = sp.diag(m * (a**2 + c**2) / 12, m * (b**2 + c**2) / 12, m * (a**2 + b**2) / 12)
R_seed = sp.ImmutableMatrix(sp.diag(1, -1, -1))
p_seed = sp.ImmutableMatrix([b / 2, a / 2, c / 2])


def test_seed_prism_tensor_at_the_corner_frame_has_the_quarter_products():
    # Solución 8: I^1 = R I^0 R^T + m (p^T p 1 - p p^T)
    expected = sp.Matrix([
        [m * (a**2 + c**2) / 3, -m * a * b / 4, -m * b * c / 4],
        [-m * a * b / 4, m * (b**2 + c**2) / 3, -m * a * c / 4],
        [-m * b * c / 4, -m * a * c / 4, m * (a**2 + b**2) / 3],
    ])
    assert sp.simplify(tensor_in_frame(I_prism, m, R_seed, p_seed) - expected) == sp.zeros(3)


def test_seed_prism_reverse_check_returns_the_tensor_at_the_centre():
    corner = tensor_in_frame(I_prism, m, R_seed, p_seed)
    assert sp.simplify(tensor_at_com(corner, m, R_seed, p_seed) - I_prism) == sp.zeros(3)
    # the seed's p_1^0 = (-b, a, c)/2 is -R^T p_C^1
    assert -R_seed.T * p_seed == sp.ImmutableMatrix([-b / 2, a / 2, c / 2])


def test_parallel_axis_for_a_shift_along_x_adds_m_d_squared_to_yy_and_zz():
    assert steiner_term(m, sp.ImmutableMatrix([d, 0, 0])) == sp.diag(0, m * d**2, m * d**2)


def test_rotation_about_z_by_90_degrees_swaps_xx_and_yy():
    Ixx, Iyy, Izz = sp.symbols("Ixx Iyy Izz", positive=True)
    Rz = sp.ImmutableMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    rotated = tensor_in_frame(sp.diag(Ixx, Iyy, Izz), m, Rz, sp.ImmutableMatrix([0, 0, 0]))
    assert rotated == sp.diag(Iyy, Ixx, Izz)


def test_com_in_a_frame_given_by_its_origin():
    R90 = sp.ImmutableMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    center = sp.ImmutableMatrix([0, 0, d])
    assert com_in_frame(center, R90, sp.ImmutableMatrix([a, 0, 0])) == sp.ImmutableMatrix([0, -a, d])
