model: scalar-body
parts:
  - file: parts/scalar-body.yaml
