# Wan & Schimmels (1995) 4-DOF seated human of thesis section 1.3 on the hard seat.
model: wan-schimmels4-hard
description: "Wan & Schimmels (1995) 4-DOF occupant on the hard seat"
parts:
  - file: ../parts/seat-hard.yaml
  - file: ../parts/occupants/wan-schimmels4.yaml
