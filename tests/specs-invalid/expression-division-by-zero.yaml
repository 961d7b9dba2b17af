model: expression-division-by-zero
parts:
  - file: parts/expression-division-by-zero.yaml
