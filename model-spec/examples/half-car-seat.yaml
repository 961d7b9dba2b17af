# Case 3 (cushions on a suspended seat, the thesis human at 21 deg) in a pitch-plane half
# car with front and rear axle inputs: `seatdyn frf model-spec/examples/half-car-seat.yaml
# --input z_rear`, `seatdyn ride model-spec/examples/half-car-seat.yaml --road C
# --speed-kmh 70` (the road reaches the rear wheels 2.8 m / v later; the model has its own
# vehicle, so no quarter car is added).
model: half-car-seat
description: "Case 3 seat and occupant in a pitch-plane half car, front and rear road inputs (25 DOF)"
parts:
  - file: parts/half-car.yaml
  - file: ../parts/seat-suspension.yaml
  - file: ../parts/seat-cushions.yaml
    set: {backrest_angle_deg: 21}
  - file: ../parts/human.yaml

# The seat designer's knobs (the thesis's Table 5.2 for the suspension and cushions, SI).
design:
  K_sv1: {min: 100, max: 10000}
  C_sv1: {min: 100, max: 5000}
  K_cv1: {min: 1000, max: 30000}
  C_cv1: {min: 100, max: 5000}
