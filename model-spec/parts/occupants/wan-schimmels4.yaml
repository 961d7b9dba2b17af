# Wan & Schimmels (1995) four-DOF seated human, values of thesis Table 1.4 (section 1.3;
# Figure 1.7, which gives the topology, is missing from the text). seatdyn's reading of the
# five spring-damper sets (docs/decisions.md): k1 lower torso-seat, k2 viscera-lower torso,
# k3 upper torso-viscera, k4 upper torso-lower torso (the spine, in parallel with the
# viscera path), k5 head-upper torso. The text also calls the lower torso "rigidly
# connected to seat"; with four DOFs and five sets it must move, on k1/C1.
part: wan_schimmels4
description: Wan & Schimmels (1995) 4-DOF seated human, vertical
role: occupant
length_unit: mm
parameters:
  m1: {value: 36, unit: kg, description: lower torso}
  m2: {value: 5.5, unit: kg, description: viscera}
  m3: {value: 15, unit: kg, description: upper torso}
  m4: {value: 4.17, unit: kg, description: head}
  k1: {value: 49340, unit: N/m}
  C1: {value: 2475, unit: N*s/m}
  k2: {value: 20000, unit: N/m}
  C2: {value: 330, unit: N*s/m}
  k3: {value: 10000, unit: N/m}
  C3: {value: 200, unit: N*s/m}
  k4: {value: 134400, unit: N/m}
  C4: {value: 250, unit: N*s/m}
  k5: {value: 192000, unit: N/m}
  C5: {value: 909.1, unit: N*s/m}
bodies:
  - {name: lower_torso, mass: m1, dofs: [z], dof_names: [z1], cg: [0, 150]}
  - {name: viscera, mass: m2, dofs: [z], dof_names: [z2], cg: [0, 300]}
  - {name: upper_torso, mass: m3, dofs: [z], dof_names: [z3], cg: [0, 450]}
  - {name: head, mass: m4, dofs: [z], dof_names: [z4], cg: [0, 700]}
elements:
  - contact:
      name: s1
      point: lower_torso
      to: seat_pan
      axes:
        - {name: z, axis: z, k: k1, c: C1, normal: true}
  - contact:
      name: s2
      point: viscera
      to: lower_torso
      axes:
        - {name: z, axis: z, k: k2, c: C2}
  - contact:
      name: s3
      point: upper_torso
      to: viscera
      axes:
        - {name: z, axis: z, k: k3, c: C3}
  - contact:
      name: s4
      point: upper_torso
      to: lower_torso
      axes:
        - {name: z, axis: z, k: k4, c: C4}
  - contact:
      name: s5
      point: head
      to: upper_torso
      axes:
        - {name: z, axis: z, k: k5, c: C5}
sites:
  seat_pan: {support_of: s1, description: seat surface}
  head: {point: head}
