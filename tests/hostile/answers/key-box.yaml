# A quick key for the hostile answer files: a box with numbers, so numeric.* items exist.
id: h-box
kind: body
title: "Box"
statement: "Mass and centre of mass of a box."
body:
  shape: cuboid
  dimensions: {x: a, y: b, z: c}
  mass: m
want: [mass, center_of_mass]
values: {a: 1, b: 2, c: 3, m: 2}
