model: angle-out-of-range
parts:
  - file: parts/angle-out-of-range.yaml
