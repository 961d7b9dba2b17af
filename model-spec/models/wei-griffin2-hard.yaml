# Wei & Griffin (1998) 2-DOF seated human of thesis section 1.3 on the hard seat.
model: wei-griffin2-hard
description: "Wei & Griffin (1998) 2-DOF occupant on the hard seat"
parts:
  - file: ../parts/seat-hard.yaml
  - file: ../parts/occupants/wei-griffin2.yaml
