part: box
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
  kz: {value: 2000, unit: N/m}
bodies:
  - {name: box, mass: m, cg: [0, 0]}
elements:
  - bushing: {name: mount, at: box.cg, to: ground, k: k, kz: kz}
