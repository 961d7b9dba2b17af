model: input-point-on-displacement
parts:
  - file: parts/input-point-on-displacement.yaml
