id: hostile
kind: body
statement: "hostile"
body:
  shape: sphere
  dimensions: {radius: R}
  mass: m
values: {R: 1e80 km, m: 1 kg}
