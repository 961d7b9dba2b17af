model: case3-0
description: "Case 3, cushions on a suspended seat; vertical backrest, upright posture (thesis section 3.3.2) (20 DOF)"
parts:
  - file: ../parts/seat-suspension.yaml
  - file: ../parts/seat-cushions.yaml
    set: {backrest_angle_deg: 0}
  - file: ../parts/human.yaml
    posture: upright

# The thesis's optimisation problem (Table 5.2): suspension and cushion parameters and their
# search bounds (SI).
design:
  K_sh1: {min: 2000, max: 100000}
  C_sh1: {min: 100, max: 10000}
  K_sv1: {min: 100, max: 10000}
  C_sv1: {min: 100, max: 5000}
  K_ch1: {min: 1000, max: 50000}
  C_ch1: {min: 100, max: 2500}
  K_cv1: {min: 1000, max: 30000}
  C_cv1: {min: 100, max: 5000}
  K_ch2: {min: 1000, max: 25000}
  C_ch2: {min: 100, max: 3000}
  K_cv2: {min: 1000, max: 50000}
  C_cv2: {min: 100, max: 3000}
