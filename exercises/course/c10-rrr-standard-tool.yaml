# Course exercise 10: the articulated (elbow) RRR arm of Spong, Hutchinson and Vidyasagar,
# "Robot Modeling and Control" (Wiley, 2006), Example 3.3 (its standard DH table: α1 = 90°,
# d1; a2; a3), with a tool frame at distance ae along x3 that pushes on a surface with a
# force F along the tool's −z axis (Craig's f_{N+1}, the force the tool exerts on the
# environment; its joint torques are J_eᵀ w, Craig, "Introduction to Robotics", 3rd ed.,
# Section 5.10), at a given configuration. Numbers as a teacher would give them.
id: c10-rrr-tool
number: 10
kind: robot
title: {es: "Brazo articulado RRR con herramienta", en: "Articulated RRR arm with a tool"}
statement:
  es: "El brazo articulado RRR, con la tabla de Denavit-Hartenberg estándar, lleva una herramienta a una distancia $a_e$ del último eje que empuja una superficie con una fuerza $F$ según su eje $-z$. Obtener el modelo dinámico y los pares en las articulaciones en la configuración dada."
  en: "The articulated RRR arm, with the standard Denavit-Hartenberg table, carries a tool at distance $a_e$ from the last axis that pushes on a surface with a force $F$ along its $-z$ axis. Find the dynamic model and the joint torques at the given configuration."
robot:
  convention: standard
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 90, a: 0, d: d1, mass: m1,
       com: [0, -lc1, 0], inertia: [Ix1, Iy1, Iz1]}
    - {joint: revolute, q: theta2, alpha: 0, a: a2, mass: m2,
       com: [lc2 - a2, 0, 0], inertia: [Ix2, Iy2, Iz2]}
    - {joint: revolute, q: theta3, alpha: 0, a: a3, mass: m3,
       com: [lc3 - a3, 0, 0], inertia: [Ix3, Iy3, Iz3]}
  tool: {alpha: 0, a: ae, d: 0, theta: 0}
  tool_wrench: {f: [0, 0, -F], n: [0, 0, 0]}
method: newton-euler
want: [dynamics, matrices]
values: {d1: 330 mm, a2: 250 mm, a3: 200 mm, ae: 60 mm, lc1: 150 mm, lc2: 125 mm, lc3: 100 mm,
         m1: 3 kg, m2: 2 kg, m3: 1.2 kg,
         Ix1: 0.012, Iy1: 0.008, Iz1: 0.012, Ix2: 0.0015, Iy2: 0.011, Iz2: 0.011,
         Ix3: 0.0008, Iy3: 0.004, Iz3: 0.004, g: 9.81 m/s^2, F: 15 N}
state: {q: [30 deg, 60 deg, -90 deg], qd: [0.5 rad/s, -0.2 rad/s, 0.4 rad/s],
        qdd: [0, 0, 0]}
