model: case2-21
description: "Case 2, seat and backrest cushions on a rigid frame; backrest at 21 deg (Liang & Chiang posture) (18 DOF)"
parts:
  - file: ../parts/seat-frame-rigid.yaml
  - file: ../parts/seat-cushions.yaml
    set: {backrest_angle_deg: 21}
  - file: ../parts/human.yaml

# The thesis's optimisation problem (Table 5.1): the eight cushion parameters and their
# search bounds (SI).
design:
  K_ch1: {min: 1000, max: 50000}
  C_ch1: {min: 100, max: 2500}
  K_cv1: {min: 1000, max: 30000}
  C_cv1: {min: 100, max: 5000}
  K_ch2: {min: 1000, max: 25000}
  C_ch2: {min: 100, max: 3000}
  K_cv2: {min: 1000, max: 50000}
  C_cv2: {min: 100, max: 3000}
