model: input-reserved-name
parts:
  - file: parts/input-reserved-name.yaml
