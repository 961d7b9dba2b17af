model: input-rate-collision
parts:
  - file: parts/input-rate-collision.yaml
