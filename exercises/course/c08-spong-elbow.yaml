# Course exercise 8: the two-link planar elbow manipulator of Spong, Hutchinson and
# Vidyasagar, "Robot Modeling and Control" (Wiley, 2006), Section 7.4.2, with link lengths
# l1, l2, centres of mass at lc1, lc2 along the links, masses m1, m2 and inertias I1, I2
# about the z axes through the centres. Gravity acts along −y (the arm moves in the vertical
# xy plane). Spong's closed forms: d11 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 c2) + I1 + I2,
# d12 = m2 (lc2² + l1 lc2 c2) + I2, d22 = m2 lc2² + I2, h = −m2 l1 lc2 s2,
# φ1 = (m1 lc1 + m2 l1) g c1 + m2 lc2 g c12, φ2 = m2 lc2 g c12.
id: c08-spong-elbow
number: 8
kind: robot
title: {es: "Manipulador planar de codo (Spong)", en: "Planar elbow manipulator (Spong)"}
statement:
  es: "Obtener por Euler-Lagrange el modelo dinámico del manipulador planar de dos eslabones con centros de masas a distancias $l_{c1}$ y $l_{c2}$ de las articulaciones, en el plano vertical $xy$ (gravedad $-g$ en $y$). Verificar que $\\dot M - 2C$ es antisimétrica."
  en: "Derive by Euler-Lagrange the dynamic model of the two-link planar manipulator whose centres of mass lie at distances $l_{c1}$ and $l_{c2}$ from the joints, in the vertical $xy$ plane (gravity $-g$ along $y$). Check that $\\dot M - 2C$ is skew-symmetric."
robot:
  convention: standard
  gravity: [0, -g, 0]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: l1, d: 0,
       mass: m1, com: [lc1 - l1, 0, 0], inertia: [Ix1, Iy1, I1]}
    - {joint: revolute, q: theta2, alpha: 0, a: l2, d: 0,
       mass: m2, com: [lc2 - l2, 0, 0], inertia: [Ix2, Iy2, I2]}
method: euler-lagrange
want: [kinematics, energies, dynamics, matrices, skew_symmetry]
