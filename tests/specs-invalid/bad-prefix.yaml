model: bad-prefix
parts:
  - file: parts/edit-box.yaml
    as: 2nd
