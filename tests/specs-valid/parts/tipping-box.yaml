part: tipping_box
description: a box on a plate that only a 1 N m/rad spring holds against its 39 N m weight moment (no equilibrium; tests/statics.rs)
length_unit: m
parameters:
  mp: {value: 5, unit: kg}
  Ip: {value: 0.2, unit: kg*m^2}
  kh: {value: 1e6, unit: N/m}
  kr: {value: 1, unit: N*m/rad}
  mb: {value: 20, unit: kg}
  kn: {value: 30000, unit: N/m}
  kx: {value: 1000, unit: N/m}
bodies:
  - {name: plate, mass: mp, inertia: Ip, cg: [0, 0]}
  - {name: box, mass: mb, cg: [0.2, 0]}
elements:
  - bushing: {name: H, at: plate, to: ground, k: kh, kr: kr}
  - contact: {name: rest, point: box, to: plate, axes: [{name: n, axis: z, k: kn, normal: true}]}
  - inclined_spring: {name: hold, from: box, to: ground, angle_deg: 0, k: kx}
