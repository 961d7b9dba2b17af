model: bushing-isotropic-and-per-axis
parts:
  - file: parts/bushing-isotropic-and-per-axis.yaml
