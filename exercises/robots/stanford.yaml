# Stanford arm (Scheinman), standard DH, SI units, joint 3 prismatic, as the Robotics Toolbox
# for Python carries it (models/DH/Stanford.py: kinematics from Stanford AIM-177, Fig. 2.3;
# dynamics from Paul 1981 "Robot manipulators: mathematics, programming and control",
# Tables 6.5 and 6.6). The toolbox's centre of mass of link 3, z = -6.447 m, is copied as it
# stands (it looks like a unit slip in the source, but it keeps the model comparable with the
# toolbox). Motor inertia is left out: rigid-body dynamics only.
id: robot-stanford
kind: robot
title: {es: "Dinámica del brazo de Stanford", en: "Dynamics of the Stanford arm"}
statement:
  es: "Obtener el modelo dinámico (τ, M, C, G) del brazo de Stanford (articulación 3 prismática)."
  en: "Obtain the dynamic model (τ, M, C, G) of the Stanford arm (joint 3 prismatic)."
robot:
  convention: standard
  angles: degrees
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: -90, a: 0, d: d1, mass: m1,
       com: [0, y1, -z1], inertia: [Ixx1, Iyy1, Izz1]}
    - {joint: revolute, q: theta2, alpha: 90, a: 0, d: d2, mass: m2,
       com: [0, -y2, 0], inertia: [Ixx2, Iyy2, Izz2]}
    - {joint: prismatic, q: d3, alpha: 0, a: a3, theta: -90, mass: m3,
       com: [0, 0, -z3], inertia: [Ixx3, Iyy3, Izz3]}
    - {joint: revolute, q: theta4, alpha: -90, a: 0, d: 0, mass: m4,
       com: [0, y4, -z4], inertia: [Ixx4, Iyy4, Izz4]}
    - {joint: revolute, q: theta5, alpha: 90, a: 0, d: 0, mass: m5,
       com: [0, y5, z5], inertia: [Ixx5, Iyy5, 0]}
    - {joint: revolute, q: theta6, alpha: 0, a: 0, d: 0, mass: m6,
       com: [0, 0, z6], inertia: [Ixx6, Iyy6, Izz6]}
method: newton-euler
want: [dynamics, matrices]
values:
  d1: 0.412
  d2: 0.154
  a3: 0.0203
  m1: 9.29
  y1: 0.0175
  z1: 0.1105
  Ixx1: 0.276
  Iyy1: 0.255
  Izz1: 0.071
  m2: 5.01
  y2: 1.054
  Ixx2: 0.108
  Iyy2: 0.018
  Izz2: 0.1
  m3: 4.25
  z3: 6.447
  Ixx3: 2.51
  Iyy3: 2.51
  Izz3: 0.006
  m4: 1.08
  y4: 0.092
  z4: 0.054
  Ixx4: 0.002
  Iyy4: 0.001
  Izz4: 0.001
  m5: 0.63
  y5: 0.566
  z5: 0.003
  Ixx5: 0.003
  Iyy5: 0.0004
  m6: 0.51
  z6: 1.554
  Ixx6: 0.013
  Iyy6: 0.013
  Izz6: 0.0003
  g: 9.81
