model: edit-point-unknown-body
parts:
  - file: parts/edit-box.yaml
    edit:
      points:
        lid.edge: [60, 10]
