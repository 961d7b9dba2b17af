model: second-document
parts:
  - file: parts/second-document.yaml
