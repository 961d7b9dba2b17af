model: redundant-joints
parts:
  - file: parts/redundant-joints.yaml
