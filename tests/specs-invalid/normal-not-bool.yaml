model: normal-not-bool
parts:
  - file: parts/normal-not-bool.yaml
