# Exercise 10 of Unit 05 (the PRR manipulator of Fig. 4) with per-student numbers: the
# dynamics stay symbolic; each student evaluates tau at the state below with their own
# masses and lengths (`variants:`, docs/variants.md).
id: u05-e10v
number: 10
kind: robot
title: {es: "Dinámica de un manipulador PRR por Newton-Euler", en: "Dynamics of a PRR manipulator by Newton-Euler"}
figure: {label: prr-variant, caption: {es: "Robot manipulador con configuración PRR.", en: "A manipulator with a PRR configuration."}}
statement:
  es: "Empleando las ecuaciones de Newton-Euler, determinar las ecuaciones dinámicas del robot manipulador mostrado en la Fig. {fig:prr-variant} y evaluar los pares y fuerzas en el estado dado, con $m_3$ = {m3} y $L_3$ = {L3}."
  en: "Using the Newton-Euler equations, determine the dynamic equations of the manipulator shown in Fig. {fig:prr-variant} and evaluate the joint forces and torques at the given state, with $m_3$ = {m3} and $L_3$ = {L3}."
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
values: {L1: 200 mm, l1: 100 mm, L2: 300 mm, l2: 150 mm, L3: 250 mm, l3: 100 mm, Le: 50 mm,
         m1: 3 kg, m2: 2 kg, m3: 1.5 kg, g: 9.81 m/s^2,
         Ix1: 0.01 kg*m^2, Iy1: 0.01 kg*m^2, Iz1: 0.01 kg*m^2,
         Ix2: 0.02 kg*m^2, Iy2: 0.02 kg*m^2, Iz2: 0.01 kg*m^2,
         Ix3: 0.015 kg*m^2, Iy3: 0.015 kg*m^2, Iz3: 0.005 kg*m^2}
state: {q: [0.2 m, 30 deg, 45 deg], qd: [0.1 m/s, 0.5 rad/s, -0.3 rad/s],
        qdd: [0.2 m/s^2, 1 rad/s^2, 0.5 rad/s^2]}
variants:
  m1: [2 kg, 2.5 kg, 3 kg, 3.5 kg]
  m2: [1.5 kg, 2 kg, 2.5 kg]
  m3: [1 kg, 1.2 kg, 1.5 kg, 1.8 kg]
  L3: {from: 200 mm, to: 400 mm, step: 25 mm}
  l3: {from: 50 mm, to: 200 mm, step: 25 mm}
constraints: ["l3 < L3"]
