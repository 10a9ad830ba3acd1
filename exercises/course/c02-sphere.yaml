# Course exercise 2: a solid sphere about its centre and about a tangent axis.
# Source: Beer, Johnston et al., "Vector Mechanics for Engineers: Dynamics", table of mass
# moments of inertia (sphere: 2mR²/5); the tangent axis by the parallel-axis theorem,
# 2mR²/5 + mR² = 7mR²/5 (Meriam & Kraige, "Engineering Mechanics: Dynamics", Appendix B).
id: c02-sphere
number: 2
kind: body
title: {es: "Esfera maciza", en: "Solid sphere"}
statement:
  es: "Calcular el tensor de inercia de una esfera maciza de radio $R$ y densidad $\\rho$ en su centro y en el sistema $\\{1\\}$, con origen en un punto de su superficie sobre el eje $x$ y ejes paralelos. Dar los valores de una bola de acero de 50 mm de radio."
  en: "Find the inertia tensor of a solid sphere of radius $R$ and density $\\rho$ at its centre and in frame $\\{1\\}$, whose origin is a point of its surface on the $x$ axis, with parallel axes. Give the values for a steel ball of radius 50 mm."
body:
  shape: sphere
  dimensions: {radius: R}
  mass: m
  density: rho
frames:
  "1": {origin: [R, 0, 0]}
values: {R: 50 mm, rho: 7850 kg/m^3}
units: {length: mm, mass: g}
