part: box
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - box
elements:
  - bushing: {name: mount, at: box.cg, to: ground, k: k}
