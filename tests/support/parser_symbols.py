"""The exercise symbols the expression-parser tests read answers against, and two helpers."""

from __future__ import annotations

import pytest
import sympy as sp

from robodyn.solvers.errors import ExpressionError
from robodyn.solvers.expressions.parser import parse_expression

NAMES = ("m m1 m2 m3 g a b c h R L1 L3 l3 x y z n s2 c2 c3 s3 d1 d1_dot d1_ddot theta2 "
         "theta2_dot theta2_ddot theta3 Ix3 Ixx1 Iz2 L3 Le").split()
S = {name: sp.Symbol(name, real=True) for name in NAMES}
m, m1, m2, m3, g, a, b, c, h, R, x, y = (S[k] for k in "m m1 m2 m3 g a b c h R x y".split())
theta2, theta2_dot, theta2_ddot = S["theta2"], S["theta2_dot"], S["theta2_ddot"]
d1, d1_dot, d1_ddot = S["d1"], S["d1_dot"], S["d1_ddot"]


def parse(text, symbols=S, **options):
    return parse_expression(text, symbols, **options)


def error_of(text, symbols=S, **options) -> ExpressionError:
    with pytest.raises(ExpressionError) as caught:
        parse_expression(text, symbols, **options)
    return caught.value
