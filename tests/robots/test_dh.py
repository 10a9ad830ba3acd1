"""DH rows in both conventions, the tool row and the frame names."""

import sympy as sp

from robodyn.solvers.robots.dh import dh_rows, dh_transform, frame_names, rotation, translation
from support.textbook_robots import planar_2r
from support.unit05_robots import L1, L2, L3, Le, d1, e10_robot, t2, t3

c, s = sp.cos, sp.sin


def test_modified_and_standard_rows_compose_in_opposite_orders():
    alpha, a, d, th = sp.symbols("alpha a d theta", real=True)
    rx = sp.Matrix([[1, 0, 0, 0], [0, c(alpha), -s(alpha), 0], [0, s(alpha), c(alpha), 0], [0, 0, 0, 1]])
    rz = sp.Matrix([[c(th), -s(th), 0, 0], [s(th), c(th), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    tx, tz = sp.eye(4), sp.eye(4)
    tx[0, 3], tz[2, 3] = a, d
    assert dh_transform("modified", alpha, a, d, th) == sp.ImmutableMatrix(rx * tx * rz * tz)
    assert dh_transform("standard", alpha, a, d, th) == sp.ImmutableMatrix(rz * tz * tx * rx)


def test_rotation_and_translation_are_the_blocks_of_the_transform():
    T = dh_transform("standard", sp.pi / 2, 2, 3, 0)
    assert rotation(T) == sp.ImmutableMatrix([[1, 0, 0], [0, 0, -1], [0, 1, 0]])
    assert translation(T) == sp.ImmutableMatrix([2, 0, 3])


def test_rows_and_frame_names_include_the_tool_when_there_is_one():
    robot = e10_robot()
    assert dh_rows(robot) == [(0, L1, d1, 0), (-sp.pi / 2, 0, L2, t2), (sp.pi / 2, 0, L3, t3),
                              (0, 0, Le, 0)]
    assert frame_names(robot) == ("1", "2", "3", "e")
    assert frame_names(planar_2r("modified")) == ("1", "2")
