# Coermann (1962) 1-DOF seated human of thesis section 1.3 on the hard seat.
model: coermann1-hard
description: "Coermann (1962) 1-DOF occupant on the hard seat"
parts:
  - file: ../parts/seat-hard.yaml
  - file: ../parts/occupants/coermann1.yaml
