# Spong's planar elbow (Spong, Hutchinson and Vidyasagar, "Robot Modeling and Control",
# 2nd ed., Sec. 6.4 and 6.5: rotor inertias reflected through the gears, J = n^2 J_m, and
# viscous plus Coulomb joint friction), standard DH, both joints driven through gears.
id: test-rr-drive
kind: robot
title: "Planar elbow with motors and friction"
statement: "Find the dynamic model of the planar elbow with its drive train."
robot:
  convention: standard
  angles: degrees
  gravity: [0, -g, 0]
  links:
    - {joint: revolute, q: q1, a: L1, mass: m1, com: [-lc1, 0, 0], inertia: [0, 0, I1],
       friction: {viscous: b1, coulomb: fc1}, motor: {inertia: Im1, ratio: n1}}
    - {joint: revolute, q: q2, a: L2, mass: m2, com: [-lc2, 0, 0], inertia: [0, 0, I2],
       friction: {viscous: b2}, motor: {inertia: Im2, ratio: n2}}
method: both
want: [dynamics, matrices]
values: {L1: 0.4 m, L2: 0.3 m, lc1: 0.2 m, lc2: 150 mm, m1: 2 kg, m2: 1.5 kg, I1: 0.03, I2: 0.012,
         b1: 0.8, fc1: 0.3, b2: 0.5, Im1: 0.0002, n1: 50, Im2: 0.0001, n2: 30, g: 9.81 m/s^2}
state: {q: [60 deg, -30 deg], qd: [0.7 rad/s, -1.2 rad/s], qdd: [1.5 rad/s^2, 0.5 rad/s^2]}
