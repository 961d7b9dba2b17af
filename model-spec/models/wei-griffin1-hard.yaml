# Wei & Griffin (1998) 1-DOF seated human of thesis section 1.3 on the hard seat.
model: wei-griffin1-hard
description: "Wei & Griffin (1998) 1-DOF occupant on the hard seat"
parts:
  - file: ../parts/seat-hard.yaml
  - file: ../parts/occupants/wei-griffin1.yaml
