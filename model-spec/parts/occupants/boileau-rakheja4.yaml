# Boileau & Rakheja (1998) four-DOF seated human, values of thesis Table 1.5 (section 1.3,
# Figure 1.8, missing from the text): seat - thigh and pelvis (m1) - lower torso (m2) -
# upper torso with chest (m3) - head (m4) in series, k_i/C_i between consecutive masses
# (k1/C1 between the seat and m1).
part: boileau_rakheja4
description: Boileau & Rakheja (1998) 4-DOF seated human, vertical
role: occupant
length_unit: mm
parameters:
  m1: {value: 12.78, unit: kg, description: thigh and pelvis}
  m2: {value: 8.62, unit: kg, description: lower torso}
  m3: {value: 28.49, unit: kg, description: upper torso with chest}
  m4: {value: 5.31, unit: kg, description: head}
  k1: {value: 90000, unit: N/m}
  C1: {value: 2064, unit: N*s/m}
  k2: {value: 162800, unit: N/m}
  C2: {value: 4585, unit: N*s/m}
  k3: {value: 183000, unit: N/m}
  C3: {value: 4750, unit: N*s/m}
  k4: {value: 310000, unit: N/m}
  C4: {value: 400, unit: N*s/m}
bodies:
  - {name: pelvis, mass: m1, dofs: [z], dof_names: [z1], cg: [0, 100]}
  - {name: lower_torso, mass: m2, dofs: [z], dof_names: [z2], cg: [0, 250]}
  - {name: upper_torso, mass: m3, dofs: [z], dof_names: [z3], cg: [0, 450]}
  - {name: head, mass: m4, dofs: [z], dof_names: [z4], cg: [0, 700]}
elements:
  - contact:
      name: s1
      point: pelvis
      to: seat_pan
      axes:
        - {name: z, axis: z, k: k1, c: C1, normal: true}
  - contact:
      name: s2
      point: lower_torso
      to: pelvis
      axes:
        - {name: z, axis: z, k: k2, c: C2}
  - contact:
      name: s3
      point: upper_torso
      to: lower_torso
      axes:
        - {name: z, axis: z, k: k3, c: C3}
  - contact:
      name: s4
      point: head
      to: upper_torso
      axes:
        - {name: z, axis: z, k: k4, c: C4}
sites:
  seat_pan: {support_of: s1, description: seat surface}
  head: {point: head}
