# A rigid occupant on a scissor-link seat suspension, its pins and rollers as
# ideal joints (exact constraints).
model: scissor-pinned
description: "Rigid occupant on a scissor-link suspension, pins as ideal joints"
parts:
  - file: parts/scissor-pinned.yaml
  - file: parts/rigid-occupant.yaml
