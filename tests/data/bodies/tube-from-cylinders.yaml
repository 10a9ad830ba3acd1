# A hollow cylinder written as a cylinder with a coaxial cylinder removed.
id: tube-from-cylinders
number: 3
kind: body
title: {es: "Cilindro hueco como diferencia de cilindros", en: "A hollow cylinder as a difference of cylinders"}
statement:
  es: "Un cilindro hueco de radios a < b y altura h, de densidad rho, se obtiene quitando a un cilindro de radio b otro de radio a. Determinar su masa y su tensor de inercia en el centro de masa y en la base, con el eje y hacia abajo."
  en: "A hollow cylinder of radii a < b and height h, density rho, is a cylinder of radius b with a cylinder of radius a removed. Find its mass and its inertia tensor at the centre of mass and at its base, with the y axis turned down."
body:
  shape: composite
  parts:
    - {name: outer, shape: cylinder, dimensions: {radius: b, height: h}, density: rho}
    - {name: hole, shape: cylinder, dimensions: {radius: a, height: h}, density: rho, remove: true}
frames:
  base: {origin: [0, 0, -h/2], axis_angle: {axis: [1, 0, 0], angle: 180 deg}}
values: {a: 30 mm, b: 50 mm, h: 120 mm, rho: 7850 kg/m^3}
units: {length: mm, mass: kg}
