model: joints-fix-everything
parts:
  - file: parts/joints-fix-everything.yaml
