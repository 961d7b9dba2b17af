model: input-without-axis
parts:
  - file: parts/input-without-axis.yaml
