model: slider-unknown-rotation
parts:
  - file: parts/slider-unknown-rotation.yaml
