model: unknown-site
parts:
  - file: parts/unknown-site.yaml
