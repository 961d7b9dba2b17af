model: carried-on-rotating-body
parts:
  - file: parts/carried-on-rotating-body.yaml
