model: input-unknown-kind
parts:
  - file: parts/input-unknown-kind.yaml
