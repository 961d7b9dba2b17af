# Boileau & Rakheja (1998) 4-DOF seated human of thesis section 1.3 on the hard seat.
model: boileau-rakheja4-hard
description: "Boileau & Rakheja (1998) 4-DOF occupant on the hard seat"
parts:
  - file: ../parts/seat-hard.yaml
  - file: ../parts/occupants/boileau-rakheja4.yaml
