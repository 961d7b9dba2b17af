model: floating-pair
parts:
  - file: parts/floating-pair.yaml
