model: design-bounds-reversed
parts:
  - file: parts/design-bounds-reversed.yaml
