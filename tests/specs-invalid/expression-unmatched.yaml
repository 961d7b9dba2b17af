model: expression-unmatched
parts:
  - file: parts/expression-unmatched.yaml
