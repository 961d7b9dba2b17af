part: second
length_unit: mm
inputs:
  z_road: {kind: displacement, ground: road, axis: x}
