model: input-ground-is-a-body
parts:
  - file: parts/input-ground-is-a-body.yaml
