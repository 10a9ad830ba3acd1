# Course exercise 3: a thick-walled tube (hollow cylinder).
# Source: Meriam & Kraige, "Engineering Mechanics: Dynamics", Appendix B (thick-walled
# cylinder: I_zz = m(a² + b²)/2, I_xx = m(3(a² + b²) + h²)/12 at the centre).
id: c03-tube
number: 3
kind: body
title: {es: "Tubo de pared gruesa", en: "Thick-walled tube"}
statement:
  es: "Un tubo de radio interior $a$, radio exterior $b$ y altura $h$ tiene masa $m$. Calcular su centro de masas y su tensor de inercia en el centro de masas y en el sistema $\\{1\\}$, con origen en el centro de su base inferior."
  en: "A tube of inner radius $a$, outer radius $b$ and height $h$ has mass $m$. Find its centre of mass and its inertia tensor at the centre of mass and in frame $\\{1\\}$, whose origin is the centre of its lower base."
body:
  shape: tube
  dimensions: {inner_radius: a, outer_radius: b, height: h}
  mass: m
  density: rho
frames:
  "1": {origin: [0, 0, -h/2]}
