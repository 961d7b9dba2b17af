model: limit-on-unknown-element
parts:
  - file: parts/limit-on-unknown-element.yaml
