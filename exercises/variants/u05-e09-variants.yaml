# Exercise 9 of Unit 05 (the cone of Fig. 2) with per-student numbers: each student gets a
# radius, a height and a material from `variants:` (robodyn sheets, docs/variants.md); a
# plain solve or render keeps the file's own values.
id: u05-e09v
number: 9
kind: body
title: {es: "Inercias de un cono", en: "Inertias of a cone"}
figure: {label: cone-variant, caption: {es: "Cálculo de inercias para un cono.", en: "Finding the inertias of a cone."}}
statement:
  es: "Sea el cono de la Fig. {fig:cone-variant}, de radio {R} y altura {h}, macizo y de densidad {rho}. Determinar la masa y $I_{xx}$, $I_{yy}$ e $I_{zz}$ para el sistema de referencia $\\{1\\}$."
  en: "Consider the solid cone of Fig. {fig:cone-variant}, of radius {R}, height {h} and density {rho}. Determine its mass and $I_{xx}$, $I_{yy}$ and $I_{zz}$ for frame $\\{1\\}$."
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
variants:
  R: {from: 80 mm, to: 120 mm, step: 5 mm}
  h: {from: 90 mm, to: 150 mm, step: 10 mm}
  rho: [2700 kg/m^3, 7850 kg/m^3, 8960 kg/m^3]   # aluminium, steel, copper
constraints: ["R < h"]
