# Unimation Puma 560, standard DH, SI units, as the Robotics Toolbox for Python carries it
# (roboticstoolbox-python 1.5, models/DH/Puma560.py: kinematics from Paul and Zhang 1986,
# dynamics from Armstrong, Khatib and Burdick 1986 "The explicit dynamic model and inertial
# parameters of the PUMA 560 arm" and Corke and Armstrong-Helouvry 1994). The toolbox puts the
# shoulder at d1 = 0.6718 m above the floor; here d1 = 0 (Corke's classic table), which moves
# the whole arm along the gravity axis and changes no torque. Motor inertia and friction are
# left out: rigid-body dynamics only.
id: robot-puma560
kind: robot
title: {es: "Dinámica del Puma 560", en: "Dynamics of the Puma 560"}
statement:
  es: "Obtener el modelo dinámico (τ, M, C, G) del robot Puma 560 con sus parámetros publicados."
  en: "Obtain the dynamic model (τ, M, C, G) of the Puma 560 robot with its published parameters."
robot:
  convention: standard
  angles: degrees
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 90, a: 0, d: 0, mass: m1,
       com: [0, 0, 0], inertia: [0, Iyy1, 0]}
    - {joint: revolute, q: theta2, alpha: 0, a: a2, d: 0, mass: m2,
       com: [-x2, y2, z2], inertia: [Ixx2, Iyy2, Izz2]}
    - {joint: revolute, q: theta3, alpha: -90, a: a3, d: d3, mass: m3,
       com: [-x3, -y3, z3], inertia: [Ixx3, Iyy3, Izz3]}
    - {joint: revolute, q: theta4, alpha: 90, a: 0, d: d4, mass: m4,
       com: [0, y4, 0], inertia: [Ixx4, Iyy4, Izz4]}
    - {joint: revolute, q: theta5, alpha: -90, a: 0, d: 0, mass: m5,
       com: [0, 0, 0], inertia: [Ixx5, Iyy5, Izz5]}
    - {joint: revolute, q: theta6, alpha: 0, a: 0, d: 0, mass: m6,
       com: [0, 0, z6], inertia: [Ixx6, Iyy6, Izz6]}
method: newton-euler
want: [dynamics, matrices]
values:
  a2: 0.4318
  a3: 0.0203
  d3: 0.15005
  d4: 0.4318
  m1: 0
  Iyy1: 0.35
  m2: 17.4
  x2: 0.3638
  y2: 0.006
  z2: 0.2275
  Ixx2: 0.13
  Iyy2: 0.524
  Izz2: 0.539
  m3: 4.8
  x3: 0.0203
  y3: 0.0141
  z3: 0.07
  Ixx3: 0.066
  Iyy3: 0.086
  Izz3: 0.0125
  m4: 0.82
  y4: 0.019
  Ixx4: 0.0018
  Iyy4: 0.0013
  Izz4: 0.0018
  m5: 0.34
  Ixx5: 0.0003
  Iyy5: 0.0004
  Izz5: 0.0003
  m6: 0.09
  z6: 0.032
  Ixx6: 0.00015
  Iyy6: 0.00015
  Izz6: 4e-05
  g: 9.81
