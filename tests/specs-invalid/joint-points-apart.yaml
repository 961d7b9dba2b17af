model: joint-points-apart
parts:
  - file: parts/joint-points-apart.yaml
