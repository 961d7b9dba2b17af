model: input-redundant
parts:
  - file: parts/input-redundant.yaml
