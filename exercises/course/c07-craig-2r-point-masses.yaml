# Course exercise 7: the planar 2R arm of Craig, "Introduction to Robotics: Mechanics and
# Control" (3rd ed., Pearson, 2005), Example 6.7: the mass of each link is a point mass at
# its distal end (m1 at l1, m2 at l2), so each link's inertia tensor at its centre is zero;
# gravity acts along −Y0. Craig's result (eq. 6.60):
#   τ1 = m2 l2²(θ̈1 + θ̈2) + m2 l1 l2 c2 (2θ̈1 + θ̈2) + (m1 + m2) l1² θ̈1 − m2 l1 l2 s2 θ̇2²
#        − 2 m2 l1 l2 s2 θ̇1 θ̇2 + m2 l2 g c12 + (m1 + m2) l1 g c1,
#   τ2 = m2 l1 l2 c2 θ̈1 + m2 l1 l2 s2 θ̇1² + m2 l2 g c12 + m2 l2²(θ̈1 + θ̈2).
id: c07-craig-2r
number: 7
kind: robot
title: {es: "Brazo planar 2R con masas puntuales (Craig)", en: "Planar 2R arm with point masses (Craig)"}
statement:
  es: "El brazo planar de dos eslabones tiene sus masas concentradas en el extremo de cada eslabón: $m_1$ a la distancia $l_1$ de la primera articulación y $m_2$ a $l_2$ de la segunda. Obtener por Newton-Euler los pares $\\tau_1$ y $\\tau_2$, con la gravedad a lo largo de $-Y_0$."
  en: "The two-link planar arm has its masses concentrated at the end of each link: $m_1$ at distance $l_1$ from the first joint and $m_2$ at $l_2$ from the second. Derive by Newton-Euler the torques $\\tau_1$ and $\\tau_2$, with gravity along $-Y_0$."
robot:
  convention: modified
  gravity: [0, -g, 0]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: 0, d: 0, mass: m1, com: [l1, 0, 0], inertia: 0}
    - {joint: revolute, q: theta2, alpha: 0, a: l1, d: 0, mass: m2, com: [l2, 0, 0], inertia: 0}
method: newton-euler
want: [kinematics, dynamics, matrices]
