# Course exercise 1: a slender rod about its centre and about one end.
# Source: the table of mass moments of inertia of common shapes in Beer, Johnston et al.,
# "Vector Mechanics for Engineers: Dynamics" (slender rod: I = mL²/12 at the centre,
# mL²/3 about an end), and Meriam & Kraige, "Engineering Mechanics: Dynamics", Appendix B.
id: c01-rod
number: 1
kind: body
title: {es: "Varilla delgada", en: "Slender rod"}
statement:
  es: "Una varilla delgada y homogénea de masa $m$ y longitud $L$ está alineada con el eje $z$. Calcular su tensor de inercia en su centro de masas y en el sistema $\\{1\\}$, paralelo al anterior y con origen en un extremo. Dar los valores para $m = 2$ kg y $L = 600$ mm."
  en: "A slender homogeneous rod of mass $m$ and length $L$ lies along the $z$ axis. Find its inertia tensor at its centre of mass and in frame $\\{1\\}$, parallel to it with its origin at one end. Give the values for $m = 2$ kg and $L = 600$ mm."
body:
  shape: rod
  dimensions: {length: L}
  mass: m
frames:
  "1": {origin: [0, 0, -L/2]}
want: [center_of_mass, inertia_com, inertia]
values: {m: 2 kg, L: 600 mm}
