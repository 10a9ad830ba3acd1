# Seed exercise 8: the prism of Fig. 1. Edges b, a, c lie along the x, y, z axes of the
# frame {xyz} at the centre of mass; frame {1} sits at a corner, where the centre of mass
# is at p_C^1 = (b/2, a/2, c/2), with R_C^1 = diag(1, -1, -1).
id: u05-e08
number: 8
kind: body
title: {es: "Tensor de inercia de un prisma", en: "Inertia tensor of a prism"}
figure: {label: prism, caption: {es: "Cálculo del tensor de inercia para un prisma.", en: "Finding the inertia tensor of a prism."}}
statement:
  es: "Sea el prisma de la Fig. {fig:prism}. Determinar el tensor de inercia con respecto al sistema de referencia $\\{1\\}$."
  en: "Consider the prism of Fig. {fig:prism}. Determine its inertia tensor with respect to frame $\\{1\\}$."
body:
  shape: cuboid
  dimensions: {x: b, y: a, z: c}
  mass: m
frames:
  "1": {R: [[1, 0, 0], [0, -1, 0], [0, 0, -1]], p_com: [b/2, a/2, c/2]}
want: [center_of_mass, inertia_com, inertia]
