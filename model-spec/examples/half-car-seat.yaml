# Case 3 (cushions on a suspended seat, the thesis human at 21 deg) in a pitch-plane half
# car with front and rear axle inputs: `seatdyn frf model-spec/examples/half-car-seat.yaml
# --input z_rear`, `seatdyn ride model-spec/examples/half-car-seat.yaml --road C
# --speed-kmh 70 --no-vehicle` (the road reaches the rear wheels 2.8 m / v later).
model: half-car-seat
description: "Case 3 seat and occupant in a pitch-plane half car, front and rear road inputs (25 DOF)"
parts:
  - file: half-car.yaml
  - file: ../parts/seat-suspension.yaml
  - file: ../parts/seat-cushions.yaml
    set: {backrest_angle_deg: 21}
  - file: ../parts/human.yaml
