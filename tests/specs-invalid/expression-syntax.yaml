model: expression-syntax
parts:
  - file: parts/expression-syntax.yaml
