# Course exercise 6: a disc (short cylinder) with an off-centre hole, a composite body.
# Source: the method of composite bodies, Hibbeler, "Engineering Mechanics: Dynamics"
# (14th ed.), Section 17.1 ("Composite bodies": the hole's moment of inertia is subtracted,
# each part shifted by the parallel-axis theorem). By hand, with m_D = ρπR²h, m_H = ρπr²h:
#   m = ρπh(R² − r²);  x_C = −r² d / (R² − r²);
#   I_zz about the disc's centre O = m_D R²/2 − (m_H r²/2 + m_H d²).
id: c06-disc-with-hole
number: 6
kind: body
title: {es: "Disco con un agujero excéntrico", en: "Disc with an off-centre hole"}
statement:
  es: "Un disco de acero de radio $R$ y espesor $h$ tiene un agujero pasante de radio $r$ cuyo centro está a la distancia $d$ del centro $O$ del disco, sobre el eje $x$. Calcular su masa, su centro de masas y su tensor de inercia en el centro de masas y en el sistema $\\{O\\}$ del centro del disco. Dar los valores para $R = 150$ mm, $h = 20$ mm, $r = 40$ mm, $d = 80$ mm."
  en: "A steel disc of radius $R$ and thickness $h$ has a through hole of radius $r$ whose centre lies at distance $d$ from the disc's centre $O$, on the $x$ axis. Find its mass, its centre of mass and its inertia tensor at the centre of mass and in the frame $\\{O\\}$ at the disc's centre. Give the values for $R = 150$ mm, $h = 20$ mm, $r = 40$ mm, $d = 80$ mm."
body:
  shape: composite
  parts:
    - {name: disc, shape: cylinder, dimensions: {radius: R, height: h}, density: rho}
    - {name: hole, shape: cylinder, dimensions: {radius: r, height: h}, density: rho,
       position: [d, 0, 0], remove: true}
frames:
  O: {origin: [0, 0, 0]}
values: {R: 150 mm, h: 20 mm, r: 40 mm, d: 80 mm, rho: 7850 kg/m^3}
units: {length: mm, mass: kg}
