model: slider-without-axis
parts:
  - file: parts/slider-without-axis.yaml
