model: case2-21-on-quarter-car
description: "Case 2 (seat and backrest cushions, backrest 21 deg) on the quarter car: the road moves the tyre, the cab floor carries the seat (20 DOF)"
# The seat's floor is the vehicle's sprung mass (its `floor` interface), so a road case
# (`optimize --also-road`, `power --spectrum road:…`) drives the tyre and the seat sees the
# cab floor, not the road.
parts:
  - file: ../parts/seat-frame-rigid.yaml
  - file: ../parts/seat-cushions.yaml
    set: {backrest_angle_deg: 21}
  - file: ../parts/human.yaml
  - file: ../vehicles/quarter-car.yaml

design:
  K_ch1: {min: 1000, max: 50000}
  C_ch1: {min: 100, max: 2500}
  K_cv1: {min: 1000, max: 30000}
  C_cv1: {min: 100, max: 5000}
  K_ch2: {min: 1000, max: 25000}
  C_ch2: {min: 100, max: 3000}
  K_cv2: {min: 1000, max: 50000}
  C_cv2: {min: 100, max: 3000}
