# Seed exercise 11: the 4-DOF RRRR robot of Fig. 6, Euler-Lagrange (Tabla 5-06, modified DH).
# Link 1's centre of mass is at (L2, 0, -L1) in frame {1}, so p_c1^0 = (L2 c1, L2 s1, 0).
id: u05-e11
number: 11
kind: robot
title: {es: "Dinámica de un robot RRRR por Euler-Lagrange", en: "Dynamics of an RRRR robot by Euler-Lagrange"}
figure: {label: rrrr, caption: {es: "Cálculo de ecuaciones dinámicas empleando las ecuaciones de EL.", en: "Finding the dynamic equations with the EL equations."}}
statement:
  es: "Obtener las ecuaciones dinámicas del robot mostrado en la figura {fig:rrrr} empleando las ecuaciones EL."
  en: "Obtain the dynamic equations of the robot shown in Figure {fig:rrrr} using the EL equations."
robot:
  convention: modified
  angles: degrees
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: 0, d: L1,
       mass: m1, com: [L2, 0, -L1], inertia: [Ixx1, Iyy1, Izz1]}
    - {joint: revolute, q: theta2, alpha: 90, a: L2, d: 0,
       mass: m2, com: [l2, 0, 0], inertia: [Ixx2, Iyy2, Izz2]}
    - {joint: revolute, q: theta3, alpha: 0, a: L3, d: 0,
       mass: m3, com: [l3, 0, 0], inertia: [Ixx3, Iyy3, Izz3]}
    - {joint: revolute, q: theta4, alpha: -90, a: L4, d: 0,
       mass: m4, com: [l4, 0, 0], inertia: [Ixx4, Iyy4, Izz4]}
method: euler-lagrange
want: [kinematics, jacobians, energies, dynamics, matrices, skew_symmetry]
