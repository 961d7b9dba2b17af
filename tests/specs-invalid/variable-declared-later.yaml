model: variable-declared-later
parts:
  - file: parts/variable-declared-later.yaml
