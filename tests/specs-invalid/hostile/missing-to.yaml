model: missing-to
parts:
  - file: parts/missing-to.yaml
