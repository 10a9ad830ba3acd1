# Seed exercise 9: the cone of Fig. 2, axis z, frame {1} at the centre of the base.
# Numeric example of the source: R = h = 100 mm, aluminium (2700 kg/m^3): m = 2827.43 g,
# I^1 = diag(7.0686e6, 7.0686e6, 8.4823e6) g mm^2.
id: u05-e09
number: 9
kind: body
title: {es: "Inercias de un cono", en: "Inertias of a cone"}
figure: {label: cone, caption: {es: "Cálculo de inercias para un cono.", en: "Finding the inertias of a cone."}}
statement:
  es: "Sea el cono de la Fig. {fig:cone}. Determinar $I_{xx}$, $I_{yy}$ e $I_{zz}$ para el sistema de referencia $\\{1\\}$."
  en: "Consider the cone of Fig. {fig:cone}. Determine $I_{xx}$, $I_{yy}$ and $I_{zz}$ for frame $\\{1\\}$."
body:
  shape: cone
  dimensions: {radius: R, height: h}
  mass: m
  density: rho
frames:
  "1": {origin: [0, 0, 0]}
want: [mass, center_of_mass, inertia_com, inertia]
values: {R: 100 mm, h: 100 mm, rho: 2700 kg/m^3}
units: {length: mm, mass: g}
