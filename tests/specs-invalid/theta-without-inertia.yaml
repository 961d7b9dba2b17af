model: theta-without-inertia
parts:
  - file: parts/theta-without-inertia.yaml
