model: unknown-role
parts:
  - file: parts/unknown-role.yaml
