"""Display nodes keep the substituted forms as written and evaluate to the real result."""

import sympy as sp

from robodyn.solvers.unevaluated import Degrees, OrderedMatAdd, cross, plus, times

V = sp.ImmutableMatrix


def test_cross_product_stays_unevaluated_until_doit():
    a, b = V([1, 0, 0]), V([0, 1, 0])
    node = cross(a, b)
    assert node.shape == (3, 1) and node.left == a and node.right == b
    assert node.doit() == V([0, 0, 1])


def test_plus_keeps_the_written_order_and_sums_to_the_result():
    x = sp.Symbol("x")
    first, second = V([x, 0, 0]), V([0, 2, 0])
    node = plus(second, first)
    assert isinstance(node, OrderedMatAdd) and node.args == (second, first)
    assert node.doit() == V([x, 2, 0])


def test_times_shows_a_product_of_matrices_without_multiplying():
    R = sp.ImmutableMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    w = V([0, 0, sp.Symbol("w")])
    node = times(R.T, w)
    assert isinstance(node, sp.MatMul) and len(node.args) == 2
    assert node.doit() == R.T * w
    nested = plus(times(R, w), cross(V([1, 0, 0]), w))
    assert nested.doit() == R * w + V([1, 0, 0]).cross(w)


def test_degrees_wraps_a_value():
    assert Degrees(sp.Integer(-90)).value == -90
