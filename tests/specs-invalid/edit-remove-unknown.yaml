model: edit-remove-unknown
parts:
  - file: parts/edit-box.yaml
    edit:
      remove: [mounting]
