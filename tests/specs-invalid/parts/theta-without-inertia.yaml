part: box
length_unit: mm
parameters:
  m: {value: 1, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - {name: box, mass: m, dofs: [z, theta], cg: [0, 0]}
elements:
  - contact: {name: mount, point: box, to: ground, axes: [{name: z, axis: z, k: k}]}
