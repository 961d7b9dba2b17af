part: box
length_unit: mm
parameters:
  m: {value: 1, unit: kg}
  I: {value: 0.1, unit: kg*m^2}
  m0: {value: 1, unit: kg}
  k: {value: 1000, unit: N/m}
  kr: {value: 100, unit: N*m/rad}
bodies:
  - {name: box, mass: m, inertia: I, cg: [0, 0]}
carried_masses:
  - {name: lid, mass: m0, on: box}
elements:
  - bushing: {name: mount, at: box, to: ground, k: k, kr: kr}
