part: box
length_unit: mm
parameters:
  m: {value: 1, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - {name: box, mass: m, cg: [0, 0]}
inputs:
  z: {kind: displacement, ground: road, axis: z}
  z_dot: {kind: force, point: box, axis: x}
elements:
  - contact: {name: mount, point: box, to: road, axes: [{name: x, axis: x, k: k}, {name: z, axis: z, k: k}]}
