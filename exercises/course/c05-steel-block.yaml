# Course exercise 5: a steel block, numbers with units.
# Source: Hibbeler, "Engineering Mechanics: Dynamics", mass moments of inertia of a
# rectangular block (I_xx = m(b² + c²)/12 at the centre; m(b² + c²)/3 about an edge frame
# at a corner); steel density 7850 kg/m³.
id: c05-steel-block
number: 5
kind: body
title: {es: "Bloque de acero", en: "Steel block"}
statement:
  es: "Un bloque de acero ($\\rho = 7850$ kg/m³) de $200 \\times 100 \\times 50$ mm tiene sus aristas a lo largo de los ejes. Calcular su masa y su tensor de inercia en el centro de masas y en el sistema $\\{1\\}$, con origen en un vértice y ejes a lo largo de las aristas, en kg y mm."
  en: "A steel block ($\\rho = 7850$ kg/m³) of $200 \\times 100 \\times 50$ mm has its edges along the axes. Find its mass and its inertia tensor at the centre of mass and in frame $\\{1\\}$, at a corner with its axes along the edges, in kg and mm."
body:
  shape: cuboid
  dimensions: {x: a, y: b, z: c}
  density: rho
frames:
  "1": {origin: [-a/2, -b/2, -c/2]}
values: {a: 200 mm, b: 100 mm, c: 50 mm, rho: 7850 kg/m^3}
units: {length: mm, mass: kg}
