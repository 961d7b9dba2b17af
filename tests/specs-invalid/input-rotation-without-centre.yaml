model: input-rotation-without-centre
parts:
  - file: parts/input-rotation-without-centre.yaml
