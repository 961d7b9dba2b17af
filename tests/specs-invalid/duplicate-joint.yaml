model: duplicate-joint
parts:
  - file: parts/duplicate-joint.yaml
