part: boxes
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - {name: a, mass: m, dofs: [z], cg: [0, 0]}
  - {name: b, mass: m, dofs: [x], cg: [0, 0]}
elements:
  - bushing: {name: mount, at: a.cg, to: ground, k: k}
  - bushing: {name: mount_b, at: b.cg, to: ground, k: k}
joints:
  - pin: {name: hinge, at: a.cg, to: b}
