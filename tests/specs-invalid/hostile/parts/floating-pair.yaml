# Two boxes joined to each other but to nothing else: the pair floats (a free mode).
part: pair
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - {name: a, mass: m, cg: [0, 0]}
  - {name: b, mass: m, cg: [500, 0]}
  - {name: c, mass: m, cg: [1000, 0]}
elements:
  - bushing: {name: ground_a, at: a.cg, to: ground, k: k}
  - bushing: {name: bc, at: b.cg, to: c, k: k}
