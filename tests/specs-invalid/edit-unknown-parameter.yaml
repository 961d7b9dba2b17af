model: edit-unknown-parameter
parts:
  - file: parts/edit-box.yaml
    edit:
      parameters:
        kk: {value: 5}
