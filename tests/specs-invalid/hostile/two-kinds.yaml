model: two-kinds
parts:
  - file: parts/two-kinds.yaml
