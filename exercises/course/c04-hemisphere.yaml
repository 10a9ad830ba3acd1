# Course exercise 4: a solid hemisphere, its centre of mass by integration.
# Source: Beer, Johnston et al., "Vector Mechanics for Engineers: Statics", centroids of
# common volumes (hemisphere: z̄ = 3R/8); the tensor at the flat face: I_xx = I_yy = I_zz
# = 2mR²/5 (Meriam & Kraige, "Engineering Mechanics: Dynamics", Appendix B).
id: c04-hemisphere
number: 4
kind: body
title: {es: "Semiesfera maciza", en: "Solid hemisphere"}
statement:
  es: "Una semiesfera maciza de radio $R$ y masa $m$ apoya su cara plana en el plano $xy$. Hallar por integración su centro de masas y su tensor de inercia en el centro de masas y en el centro de la cara plana, sistema $\\{1\\}$."
  en: "A solid hemisphere of radius $R$ and mass $m$ rests its flat face on the $xy$ plane. Find by integration its centre of mass and its inertia tensor at the centre of mass and at the centre of the flat face, frame $\\{1\\}$."
body:
  shape: custom
  mass: m
  density: rho
  region:
    coordinates: spherical
    bounds: {r: [0, R], theta: [0, pi/2], phi: [0, 2*pi]}
frames:
  "1": {origin: [0, 0, 0]}
