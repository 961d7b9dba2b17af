# Suggs et al. (1969) 3-DOF seated human of thesis section 1.3 on the seat cushion of Case 2 (rigid frame).
model: suggs3-cushions
description: "Suggs et al. (1969) 3-DOF occupant on the seat cushion of Case 2 (rigid frame)"
parts:
  - file: ../parts/seat-frame-rigid.yaml
  - file: ../parts/seat-cushions.yaml
  - file: ../parts/occupants/suggs3.yaml

# The seat cushion's vertical stiffness and damping, with the thesis's Table 5.1 bounds (SI).
design:
  K_cv1: {min: 1000, max: 30000}
  C_cv1: {min: 100, max: 5000}
