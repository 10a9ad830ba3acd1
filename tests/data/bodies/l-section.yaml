# An L-shaped bracket of two steel blocks (a textbook composite section).
id: l-section
number: 2
kind: body
title: {es: "Escuadra en L", en: "An L-shaped bracket"}
statement:
  es: >-
    Una escuadra de acero está formada por un bloque horizontal de a x t x w y un bloque
    vertical de t x (b - t) x w apoyado sobre su extremo. El sistema del cuerpo tiene su
    origen en la esquina exterior. Determinar el centro de masa y el tensor de inercia en él
    y en el sistema {E}, girado 30° alrededor de z.
  en: >-
    A steel bracket is made of a horizontal block a x t x w and a vertical block
    t x (b - t) x w standing on its end. The body frame has its origin at the outer corner.
    Find the centre of mass, the inertia tensor there and in frame {E}, turned 30° about z.
body:
  shape: composite
  parts:
    - {name: foot, shape: cuboid, dimensions: {x: a, y: t, z: w}, density: rho, position: [a/2, t/2, 0]}
    - {name: web, shape: cuboid, dimensions: {x: t, y: b - t, z: w}, density: rho,
       position: [t/2, t + (b - t)/2, 0]}
frames:
  E: {origin: [0, 0, 0], rpy: [0, 0, 30 deg]}
values: {a: 0.12, b: 0.08, t: 0.01, w: 0.04, rho: 7850}
