model: bom
parts:
  - file: parts/bom.yaml
