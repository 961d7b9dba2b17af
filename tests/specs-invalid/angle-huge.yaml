model: angle-huge
parts:
  - file: parts/angle-huge.yaml
