# Test key for term credit: a horizontal planar 2R arm (gravity along the joint axes, so no
# gravity torque) with point masses m1, m2 at the link ends. Its tau_1 has 8 terms:
#   (l1^2 m1 + l1^2 m2 + 2 l1 l2 m2 c2 + l2^2 m2) theta1_ddot + (l2^2 m2 + l1 l2 m2 c2) theta2_ddot
#   - 2 l1 l2 m2 s2 theta1_dot theta2_dot - l1 l2 m2 s2 theta2_dot^2
id: t-arm
kind: robot
title: "A horizontal planar arm"
statement: "Dynamic equations of a horizontal planar 2R arm with point masses at the link ends."
robot:
  convention: standard
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: l1, d: 0, mass: m1, com: [0, 0, 0], inertia: 0}
    - {joint: revolute, q: theta2, alpha: 0, a: l2, d: 0, mass: m2, com: [0, 0, 0], inertia: 0}
method: euler-lagrange
want: [dynamics, matrices]
