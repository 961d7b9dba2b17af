model: edit-retarget-unknown
parts:
  - file: parts/edit-box.yaml
    edit:
      retarget:
        mounting: {to: ground}
