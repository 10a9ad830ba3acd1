# A quick key for the hostile answer files: a box with numbers, so numeric.* items exist.
id: h-box
kind: body
title: "Box"
statement: "Mass, centre of mass and inertia tensor of a box."
body:
  shape: cuboid
  dimensions: {x: a, y: b, z: c}
  mass: m
want: [mass, center_of_mass, inertia_com]
values: {a: 1, b: 2, c: 3, m: 2}
