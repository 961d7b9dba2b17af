# A rigid occupant on a scissor-link seat suspension, its pins and rollers as
# 1e9 N/m bushings (the penalty model of scissor-pinned.yaml).
model: scissor-bushed
description: "Rigid occupant on a scissor-link suspension, pins as 1e9 N/m bushings"
parts:
  - file: parts/scissor-bushed.yaml
  - file: parts/rigid-occupant.yaml
