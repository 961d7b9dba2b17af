# Allen (1978) two-DOF seated human, as printed in the thesis (section 1.3, Figure 1.4,
# missing from the text): the body (m1) sits on the seat, the head (m2) on the body.
part: allen2
description: Allen (1978) 2-DOF seated human, vertical
role: occupant
length_unit: mm
parameters:
  m1: {value: 51.3, unit: kg, description: body}
  m2: {value: 5.5, unit: kg, description: head}
  k1: {value: 74300, unit: N/m, description: "body-seat (printed 74300 +- 17400)"}
  C1: {value: 2807, unit: N*s/m, description: "printed 2807 +- 1007"}
  k2: {value: 41000, unit: N/m, description: "head-body (printed 41000 +- 24100)"}
  C2: {value: 318, unit: N*s/m, description: "printed 318 +- 161"}
bodies:
  - {name: upper_body, mass: m1, dofs: [z], dof_names: [z1], cg: [0, 300]}
  - {name: head, mass: m2, dofs: [z], dof_names: [z2], cg: [0, 700]}
elements:
  - contact:
      name: s1
      point: upper_body
      to: seat_pan
      axes:
        - {name: z, axis: z, k: k1, c: C1, normal: true}
  - contact:
      name: s2
      point: head
      to: upper_body
      axes:
        - {name: z, axis: z, k: k2, c: C2}
sites:
  seat_pan: {support_of: s1, description: seat surface}
  head: {point: head}
