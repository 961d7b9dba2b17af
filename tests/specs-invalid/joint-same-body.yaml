model: joint-same-body
parts:
  - file: parts/joint-same-body.yaml
