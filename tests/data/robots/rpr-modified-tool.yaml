# A modified-DH (Craig's convention, "Introduction to Robotics", 3rd ed., Ch. 3 and 6) RPR
# arm made up for the oracle tests: a revolute base, a prismatic boom and a revolute wrist,
# a full inertia tensor on the boom, a rotated tool frame and a general tool wrench; gravity
# along -x of the base (the arm lies on a wall, as in Unit 05's exercise 10).
id: test-rpr-modified-tool
kind: robot
title: "RPR arm (Craig's convention) with a tool wrench"
statement: "Find the dynamic model of the RPR arm and the joint forces at the given state."
robot:
  convention: modified
  angles: degrees
  gravity: [-g, 0, 0]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: 0, d: L1, mass: m1,
       com: [0, 0, -l1], inertia: [Ix1, Iy1, Iz1]}
    - {joint: prismatic, q: d2, alpha: 90, a: 0, offset: L2, mass: m2,
       com: [0, 0, -l2], inertia: [[I2xx, I2xy, 0], [I2xy, I2yy, 0], [0, 0, I2zz]]}
    - {joint: revolute, q: theta3, alpha: -90, a: 0, d: 0, mass: m3,
       com: [l3, 0, 0], inertia: [Ix3, Iy3, Iz3]}
  tool: {alpha: 0, a: Le, d: 0, theta: 30}
  tool_wrench: {f: [fx, fy, fz], n: [nx, ny, nz]}
method: both
want: [dynamics, matrices]
values: {L1: 0.5 m, L2: 200 mm, l1: 0.25, l2: 0.3, l3: 0.1, Le: 80 mm, m1: 5 kg, m2: 2.5 kg,
         m3: 1 kg, Ix1: 0.05, Iy1: 0.05, Iz1: 0.02, I2xx: 0.04, I2yy: 0.05, I2zz: 0.02,
         I2xy: 0.005, Ix3: 0.002, Iy3: 0.004, Iz3: 0.004, g: 9.81 m/s^2,
         fx: 3, fy: -4, fz: 6, nx: 0.2, ny: -0.1, nz: 0.3}
state: {q: [20 deg, 0.15 m, -35 deg], qd: [0.8 rad/s, 0.2 m/s, 1.5 rad/s],
        qdd: [-0.4 rad/s^2, 0.3 m/s^2, 1 rad/s^2]}
