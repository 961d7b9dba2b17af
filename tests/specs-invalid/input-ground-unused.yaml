model: input-ground-unused
parts:
  - file: parts/input-ground-unused.yaml
