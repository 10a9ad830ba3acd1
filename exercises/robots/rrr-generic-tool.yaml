# A 3-joint revolute arm in standard DH with generic geometry: every link has a length a and
# an offset d, the twists are 90°, 0° and 30° (not only 0° and ±90°), every centre of mass is
# off the link axes and every link has a full inertia tensor (products of inertia too); a tool
# frame sits at a and d from the last frame. Solved in readable form it exercises the
# trigonometric simplification and the quiet Newton-Euler / Euler-Lagrange cross-check on
# expressions with no zeros to prune.
id: robot-rrr-generic-tool
kind: robot
title: {es: "Brazo RRR genérico con herramienta", en: "Generic RRR arm with a tool"}
statement:
  es: "Obtener el modelo dinámico (τ, M, C, G) de un brazo RRR de geometría genérica con herramienta."
  en: "Obtain the dynamic model (τ, M, C, G) of an RRR arm of generic geometry with a tool."
robot:
  convention: standard
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 90, a: a1, d: d1, mass: m1,
       com: [x1, y1, z1], inertia: [Ixx1, Iyy1, Izz1, Ixy1, Ixz1, Iyz1]}
    - {joint: revolute, q: theta2, alpha: 0, a: a2, d: d2, mass: m2,
       com: [x2, y2, z2], inertia: [Ixx2, Iyy2, Izz2, Ixy2, Ixz2, Iyz2]}
    - {joint: revolute, q: theta3, alpha: 30, a: a3, d: d3, mass: m3,
       com: [x3, y3, z3], inertia: [Ixx3, Iyy3, Izz3, Ixy3, Ixz3, Iyz3]}
  tool: {alpha: 0, a: ae, d: de, theta: 0}
method: newton-euler
want: [dynamics, matrices]
