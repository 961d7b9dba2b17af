model: edit-added-element-error
parts:
  - file: parts/edit-box.yaml
    edit:
      elements:
        - bushing: {name: extra, at: box.edge, to: crate, k: k}
