part: box
length_unit: mm
variables:
  width: 300
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
bodies:
  - name: box
    mass: m
    cg: [0, 0]
    points:
      edge: ["-$width / 2", "2 * $height"]
elements:
  - contact: {name: mount, point: box.edge, to: ground, axes: [{name: x, axis: x, k: k}, {name: z, axis: z, k: k}]}
