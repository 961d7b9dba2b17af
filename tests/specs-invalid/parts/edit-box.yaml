part: box
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - {name: box, mass: m, cg: [0, 0], points: {edge: [50, 10]}}
elements:
  - bushing: {name: mount, at: box.edge, to: ground, k: k}
sites:
  head: {point: box.edge}
