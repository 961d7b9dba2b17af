model: input-duplicate
parts:
  - file: parts/input-duplicate.yaml
  - file: parts/input-duplicate-2.yaml
