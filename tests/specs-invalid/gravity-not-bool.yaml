model: gravity-not-bool
gravity: 9.81
parts:
  - file: parts/gravity-box.yaml
