part: boxes
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  I: {value: 0.01, unit: kg*m^2}
  k: {value: 1000, unit: N/m}
bodies:
  - {name: a, mass: m, inertia: I, cg: [0, 0], points: {end: [100, 0]}}
  - {name: b, mass: m, inertia: I, cg: [200, 0], points: {end: [100, 0], far: [300, 0]}}
elements:
  - bushing: {name: mount, at: a.cg, to: ground, k: k}
  - bushing: {name: mount_b, at: b.far, to: ground, k: k}
joints:
  - pin: {name: hinge, at: a.end, to: b.far}
