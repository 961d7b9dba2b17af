model: input-drives-nothing
parts:
  - file: parts/input-drives-nothing.yaml
