model: site-on-unknown-element
parts:
  - file: parts/site-on-unknown-element.yaml
