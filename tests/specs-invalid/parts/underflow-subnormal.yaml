part: box
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1e-310, unit: N/m}
bodies:
  - {name: box, mass: m, cg: [0, 0]}
elements:
  - contact: {name: mount, point: box, to: ground, axes: [{name: x, axis: x, k: k}, {name: z, axis: z, k: k}]}
