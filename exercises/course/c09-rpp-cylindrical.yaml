# Course exercise 9: a cylindrical RPP arm: a vertical revolute base, a vertical prismatic
# lift and a horizontal prismatic reach, as the cylindrical manipulator of Spong, Hutchinson
# and Vidyasagar, "Robot Modeling and Control" (Wiley, 2006), Example 3.2 (its DH table),
# with the dynamics of Craig, "Introduction to Robotics" (3rd ed.), Section 6.7.
# Link 1 turns about z0; link 2 slides along z1 (up); link 3 slides along its own axis.
id: c09-rpp-cylindrical
number: 9
kind: robot
title: {es: "Robot cilíndrico RPP", en: "Cylindrical RPP robot"}
statement:
  es: "Para el robot cilíndrico RPP (base giratoria, columna y brazo prismáticos), con la tabla de Denavit-Hartenberg estándar, obtener por Newton-Euler las ecuaciones dinámicas y las matrices $M$, $C$ y $G$."
  en: "For the cylindrical RPP robot (a turning base, a prismatic column and a prismatic arm), with the standard Denavit-Hartenberg table, derive by Newton-Euler the dynamic equations and the matrices $M$, $C$ and $G$."
robot:
  convention: standard
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: 0, d: L1,
       mass: m1, com: [0, 0, -l1], inertia: [Ix1, Iy1, Iz1]}
    - {joint: prismatic, q: d2, alpha: -90, a: 0, theta: 0,
       mass: m2, com: [0, l2, 0], inertia: [Ix2, Iy2, Iz2]}
    - {joint: prismatic, q: d3, alpha: 0, a: 0, theta: 0,
       mass: m3, com: [0, 0, -l3], inertia: [Ix3, Iy3, Iz3]}
method: both
want: [kinematics, dynamics, matrices, skew_symmetry]
