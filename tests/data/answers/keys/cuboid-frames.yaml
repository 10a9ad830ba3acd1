# Test key: a cuboid (edges a, b, c along x, y, z) with two frames. Frame {1} cycles the
# axes (x -> y -> z -> x), so R I R^T and R^T I R differ; frame {2} sits at a corner.
id: t-cuboid
kind: body
title: "Cuboid in two frames"
statement: "Inertia tensor of the cuboid in frames {1} and {2}."
body:
  shape: cuboid
  dimensions: {x: a, y: b, z: c}
  mass: m
frames:
  "1": {R: [[0, 0, 1], [1, 0, 0], [0, 1, 0]], p_com: [0, 0, c/2]}
  "2": {origin: [-a/2, -b/2, -c/2]}
want: [mass, center_of_mass, inertia_com, inertia]
points: {inertia.1: 2}
