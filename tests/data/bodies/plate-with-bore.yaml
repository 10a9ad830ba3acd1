# A link plate with a bore, a tip mass and an arm (the contract of issue 11, written out).
id: plate-with-bore
number: 1
kind: body
title: {es: "Placa con agujero, masa en la punta y brazo", en: "A plate with a bore, a tip mass and an arm"}
statement:
  es: >-
    Una placa de espesor t y densidad rho tiene un agujero pasante de radio r centrado en
    x = a/4; en su extremo x = a/2 lleva una masa puntual m_t y en su borde y = b/2 una
    varilla esbelta de masa m_r y longitud L, paralela al eje y. Determinar la masa, el
    centro de masa y el tensor de inercia en el centro de masa y en el sistema {1}.
  en: >-
    A plate of thickness t and density rho has a through bore of radius r centred at x = a/4;
    its end x = a/2 carries a point mass m_t and its edge y = b/2 a slender rod of mass m_r
    and length L, parallel to the y axis. Find the mass, the centre of mass and the inertia
    tensor at the centre of mass and in frame {1}.
body:
  shape: composite
  parts:
    - {name: plate, shape: cuboid, dimensions: {x: a, y: b, z: t}, density: rho, position: [0, 0, 0]}
    - {name: bore, shape: cylinder, dimensions: {radius: r, height: t}, density: rho,
       position: [a/4, 0, 0], remove: true}
    - {name: tip, shape: point, mass: m_t, position: [a/2, 0, 0]}
    - {name: arm, shape: rod, dimensions: {length: L}, mass: m_r, position: [0, b/2 + L/2, 0],
       rpy: [90 deg, 0, 0]}
frames:
  "1": {origin: [a/2, 0, 0], rpy: [0, 0, 90 deg]}
values: {a: 200 mm, b: 80 mm, t: 10 mm, r: 20 mm, rho: 2700 kg/m^3, m_t: 0.5 kg, m_r: 0.2 kg, L: 100 mm}
units: {length: mm, mass: g}
