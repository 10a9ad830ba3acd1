id: hostile
kind: body
statement: "hostile"
body:
  shape: sphere
  dimensions: {radius: R}
  mass: m
values: {R: 1, m: 1e400}
