model: expression-unclosed
parts:
  - file: parts/expression-unclosed.yaml
