# Wan & Schimmels (1995) 4-DOF seated human of thesis section 1.3 on the cushioned, suspended seat of Case 3.
model: wan-schimmels4-suspension
description: "Wan & Schimmels (1995) 4-DOF occupant on the cushioned, suspended seat of Case 3"
parts:
  - file: ../parts/seat-suspension.yaml
  - file: ../parts/seat-cushions.yaml
  - file: ../parts/occupants/wan-schimmels4.yaml

# The vertical suspension and seat cushion, with the thesis's Table 5.2 bounds (SI).
design:
  K_sv1: {min: 100, max: 10000}
  C_sv1: {min: 100, max: 5000}
  K_cv1: {min: 1000, max: 30000}
  C_cv1: {min: 100, max: 5000}
