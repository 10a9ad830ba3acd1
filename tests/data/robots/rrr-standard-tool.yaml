# An articulated RRR arm (standard DH, Spong, Hutchinson and Vidyasagar, "Robot Modeling and
# Control", 2nd ed., Sec. 3.3.1, the elbow manipulator) with a tool frame and a tool wrench,
# written as a teacher would; every parameter has a value, the state is a textbook one.
id: test-rrr-tool
kind: robot
title: "RRR elbow arm with a tool wrench"
statement: "Find the dynamic model of the elbow arm and the joint torques at the given state."
robot:
  convention: standard
  angles: degrees
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 90, a: 0, d: d1, mass: m1,
       com: [0, -lc1, 0], inertia: [Ix1, Iy1, Iz1]}
    - {joint: revolute, q: theta2, alpha: 0, a: a2, mass: m2,
       com: [-lc2, 0, 0], inertia: [Ix2, Iy2, Iz2]}
    - {joint: revolute, q: theta3, alpha: 0, a: a3, mass: m3,
       com: [-lc3, 0, 0], inertia: [Ix3, Iy3, Iz3]}
  tool: {alpha: 0, a: ae, d: 0, theta: 0}
  tool_wrench: {f: [fx, fy, fz], n: [0, 0, nz]}
method: newton-euler
want: [dynamics, matrices]
values: {d1: 400 mm, a2: 0.35, a3: 300 mm, lc1: 0.2, lc2: 175 mm, lc3: 0.15, ae: 50 mm,
         m1: 4 kg, m2: 3, m3: 2 kg, Ix1: 0.02, Iy1: 0.01, Iz1: 0.02,
         Ix2: 0.002, Iy2: 0.03, Iz2: 0.03, Ix3: 0.001, Iy3: 0.015, Iz3: 0.015,
         g: 9.81 m/s^2, fx: 5, fy: -2, fz: 10, nz: 0.5}
state: {q: [30 deg, 45 deg, -60 deg], qd: [1 rad/s, 0.5 rad/s, -0.3 rad/s],
        qdd: [0.5 rad/s^2, -1 rad/s^2, 2 rad/s^2]}
