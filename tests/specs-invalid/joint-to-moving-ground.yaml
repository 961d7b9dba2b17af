model: joint-to-moving-ground
parts:
  - file: parts/joint-to-moving-ground.yaml
