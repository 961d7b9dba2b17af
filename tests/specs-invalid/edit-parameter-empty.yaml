model: edit-parameter-empty
parts:
  - file: parts/edit-box.yaml
    edit:
      parameters:
        k: {description: stiffer}
