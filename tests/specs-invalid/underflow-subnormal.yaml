model: underflow-subnormal
parts:
  - file: parts/underflow-subnormal.yaml
