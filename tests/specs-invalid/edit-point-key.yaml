model: edit-point-key
parts:
  - file: parts/edit-box.yaml
    edit:
      points:
        edge: [60, 10]
