model: underflow
parts:
  - file: parts/underflow.yaml
