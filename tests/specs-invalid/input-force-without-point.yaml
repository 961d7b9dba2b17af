model: input-force-without-point
parts:
  - file: parts/input-force-without-point.yaml
