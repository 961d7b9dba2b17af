model: expression-unknown-variable
parts:
  - file: parts/expression-unknown-variable.yaml
