model: edit-remove-unknown-site
parts:
  - file: parts/edit-box.yaml
    edit:
      remove_sites: [feet]
