# Franka Emika Panda, modified DH (Craig), SI units. Kinematics: Franka's published table
# (frankaemika.github.io/docs/control_parameters.html: a = [0, 0, 0, 0.0825, -0.0825, 0, 0.088],
# d = [0.333, 0, 0.316, 0, 0.384, 0, 0], alpha = [0, -90, 90, 90, -90, 90, 90] degrees, flange
# d = 0.107). Inertial parameters: Gaz, Cognetti, Oliva, Robuffo Giordano and De Luca 2019,
# "Dynamic identification of the Franka Emika Panda robot with retrieval of feasible
# parameters using penalty-based optimization", IEEE RA-L 4(4), as the Robotics Toolbox for
# Python carries them (models/DH/Panda.py). The toolbox writes link 7 in the flange frame
# (d7 = 0.107, com z = -0.045403); here frame 7 is Franka's (d7 = 0, com z = 0.061597) and the
# flange is the tool frame, which is the same body. Centre-of-mass signs are written in the
# table so that every named length is positive; a5 = 0.0825 stands for Franka's a = -0.0825.
id: robot-panda
kind: robot
title: {es: "Dinámica del Franka Emika Panda", en: "Dynamics of the Franka Emika Panda"}
statement:
  es: "Obtener el modelo dinámico (τ, M, C, G) del robot Panda (7 articulaciones) con sus parámetros identificados."
  en: "Obtain the dynamic model (τ, M, C, G) of the Panda robot (7 joints) with its identified parameters."
robot:
  convention: modified
  angles: degrees
  gravity: [0, 0, -g]
  links:
    - {joint: revolute, q: theta1, alpha: 0, a: 0, d: d1, mass: m1,
       com: [x1, y1, 0], inertia: [Ixx1, Iyy1, Izz1, Ixy1, Ixz1, Iyz1]}
    - {joint: revolute, q: theta2, alpha: -90, a: 0, d: 0, mass: m2,
       com: [-x2, -y2, z2], inertia: [Ixx2, Iyy2, Izz2, Ixy2, Ixz2, Iyz2]}
    - {joint: revolute, q: theta3, alpha: 90, a: 0, d: d3, mass: m3,
       com: [x3, y3, -z3], inertia: [Ixx3, Iyy3, Izz3, Ixy3, Ixz3, Iyz3]}
    - {joint: revolute, q: theta4, alpha: 90, a: a4, d: 0, mass: m4,
       com: [-x4, y4, z4], inertia: [Ixx4, Iyy4, Izz4, Ixy4, Ixz4, Iyz4]}
    - {joint: revolute, q: theta5, alpha: -90, a: -a5, d: d5, mass: m5,
       com: [-x5, y5, -z5], inertia: [Ixx5, Iyy5, Izz5, Ixy5, Ixz5, Iyz5]}
    - {joint: revolute, q: theta6, alpha: 90, a: 0, d: 0, mass: m6,
       com: [x6, -y6, -z6], inertia: [Ixx6, Iyy6, Izz6, Ixy6, Ixz6, Iyz6]}
    - {joint: revolute, q: theta7, alpha: 90, a: a7, d: 0, mass: m7,
       com: [x7, -y7, z7], inertia: [Ixx7, Iyy7, Izz7, Ixy7, Ixz7, Iyz7]}
  tool: {alpha: 0, a: 0, d: d_flange, theta: 0}
method: newton-euler
want: [dynamics, matrices]
values:
  d1: 0.333
  d3: 0.316
  a4: 0.0825
  a5: 0.0825
  d5: 0.384
  a7: 0.088
  m1: 4.970684
  x1: 0.003875
  y1: 0.002081
  Ixx1: 0.70337
  Iyy1: 0.70661
  Izz1: 0.009117
  Ixy1: -0.000139
  Ixz1: 0.006772
  Iyz1: 0.019169
  m2: 0.646926
  x2: 0.003141
  y2: 0.02872
  z2: 0.003495
  Ixx2: 0.007962
  Iyy2: 0.02811
  Izz2: 0.025995
  Ixy2: -0.003925
  Ixz2: 0.010254
  Iyz2: 0.000704
  m3: 3.228604
  x3: 0.027518
  y3: 0.039252
  z3: 0.066502
  Ixx3: 0.037242
  Iyy3: 0.036155
  Izz3: 0.01083
  Ixy3: -0.004761
  Ixz3: -0.011396
  Iyz3: -0.012805
  m4: 3.587895
  x4: 0.05317
  y4: 0.104419
  z4: 0.027454
  Ixx4: 0.025853
  Iyy4: 0.019552
  Izz4: 0.028323
  Ixy4: 0.007796
  Ixz4: -0.001332
  Iyz4: 0.008641
  m5: 1.225946
  x5: 0.011953
  y5: 0.041065
  z5: 0.038437
  Ixx5: 0.035549
  Iyy5: 0.029474
  Izz5: 0.008627
  Ixy5: -0.002117
  Ixz5: -0.004037
  Iyz5: 0.000229
  m6: 1.666555
  x6: 0.060149
  y6: 0.014117
  z6: 0.010517
  Ixx6: 0.001964
  Iyy6: 0.004354
  Izz6: 0.005433
  Ixy6: 0.000109
  Ixz6: -0.001158
  Iyz6: 0.000341
  m7: 0.735522
  x7: 0.010517
  y7: 0.004252
  z7: 0.061597
  Ixx7: 0.012516
  Iyy7: 0.010027
  Izz7: 0.004815
  Ixy7: -0.000428
  Ixz7: -0.001196
  Iyz7: -0.000741
  d_flange: 0.107
  g: 9.81
