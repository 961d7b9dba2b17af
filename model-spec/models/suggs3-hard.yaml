# Suggs et al. (1969) 3-DOF seated human of thesis section 1.3 on the hard seat.
model: suggs3-hard
description: "Suggs et al. (1969) 3-DOF occupant on the hard seat"
parts:
  - file: ../parts/seat-hard.yaml
  - file: ../parts/occupants/suggs3.yaml
