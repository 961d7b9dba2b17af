model: edit-cg-at
parts:
  - file: parts/edit-box.yaml
    edit:
      points:
        box.cg: {at: box.edge}
