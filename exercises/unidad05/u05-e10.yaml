# Seed exercise 10: the PRR manipulator of Fig. 4, Newton-Euler (Tabla 01, modified DH).
# The source's tau_1 and M_11 drop m_1 (the slider's own mass moves with d_1 as well):
# robodyn's answer is (m1 + m2 + m3) d1_ddot - m3 (L3 + l3)(s2 theta2_ddot + c2 theta2_dot^2).
id: u05-e10
number: 10
kind: robot
title: {es: "Dinámica de un manipulador PRR por Newton-Euler", en: "Dynamics of a PRR manipulator by Newton-Euler"}
figure: {label: prr, caption: {es: "Robot manipulador con configuración PRR.", en: "A manipulator with a PRR configuration."}}
statement:
  es: "Empleando las ecuaciones de Newton-Euler, determinar las ecuaciones dinámicas del robot manipulador mostrado en la Fig. {fig:prr}."
  en: "Using the Newton-Euler equations, determine the dynamic equations of the manipulator shown in Fig. {fig:prr}."
robot:
  convention: modified
  angles: degrees
  gravity: [-g, 0, 0]
  links:
    - {joint: prismatic, q: d1, alpha: 0, a: L1, theta: 0,
       mass: m1, com: [0, 0, -l1], inertia: [Ix1, Iy1, Iz1]}
    - {joint: revolute, q: theta2, alpha: -90, a: 0, d: L2,
       mass: m2, com: [0, 0, -l2], inertia: [Ix2, Iy2, Iz2]}
    - {joint: revolute, q: theta3, alpha: 90, a: 0, d: L3,
       mass: m3, com: [0, 0, l3], inertia: [Ix3, Iy3, Iz3]}
  tool: {alpha: 0, a: 0, d: Le, theta: 0}
method: newton-euler
want: [kinematics, dynamics, matrices, skew_symmetry]
