model: expression-dangling
parts:
  - file: parts/expression-dangling.yaml
