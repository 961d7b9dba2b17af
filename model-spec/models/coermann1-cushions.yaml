# Coermann (1962) 1-DOF seated human of thesis section 1.3 on the seat cushion of Case 2 (rigid frame).
model: coermann1-cushions
description: "Coermann (1962) 1-DOF occupant on the seat cushion of Case 2 (rigid frame)"
parts:
  - file: ../parts/seat-frame-rigid.yaml
  - file: ../parts/seat-cushions.yaml
  - file: ../parts/occupants/coermann1.yaml

# The seat cushion's vertical stiffness and damping, with the thesis's Table 5.1 bounds (SI).
design:
  K_cv1: {min: 1000, max: 30000}
  C_cv1: {min: 100, max: 5000}
