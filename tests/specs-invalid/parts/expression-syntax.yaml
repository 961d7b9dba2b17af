part: box
length_unit: mm
variables:
  tilt: 10
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - {name: box, mass: m, cg: [0, 0]}
elements:
  - contact: {name: mount, point: box, to: ground, axes: [{name: a, angle_deg: $tilt + * 2, k: k}, {name: z, axis: z, k: k}]}
