id: hostile
kind: body
statement: "hostile"
body:
  shape: sphere
  dimensions: {radius: R}
  mass: .nan
