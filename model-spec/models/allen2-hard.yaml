# Allen (1978) 2-DOF seated human of thesis section 1.3 on the hard seat.
model: allen2-hard
description: "Allen (1978) 2-DOF occupant on the hard seat"
parts:
  - file: ../parts/seat-hard.yaml
  - file: ../parts/occupants/allen2.yaml
