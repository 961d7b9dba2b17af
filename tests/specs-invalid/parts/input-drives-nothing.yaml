part: box
length_unit: mm
parameters:
  m: {value: 1, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - {name: box, mass: m, cg: [0, 0], dofs: [z]}
inputs:
  z_road: {kind: displacement, ground: road, axis: z}
  push: {kind: force, point: box, axis: x}
elements:
  - contact: {name: mount, point: box, to: road, axes: [{name: z, axis: z, k: k}]}
