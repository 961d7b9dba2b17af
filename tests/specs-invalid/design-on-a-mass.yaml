model: design-on-a-mass
parts:
  - file: parts/design-on-a-mass.yaml
