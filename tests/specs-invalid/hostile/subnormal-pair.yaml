model: subnormal-pair
parts:
  - file: parts/subnormal-pair.yaml
