# Wei & Griffin (1998) one-DOF seated human, as printed in the thesis (section 1.3,
# Figure 1.2, missing from the text): the buttocks and legs (m0) are in rigid contact with
# the seat and move with the seat pan; the upper body (m1) is on one spring-damper.
part: wei_griffin1
description: Wei & Griffin (1998) 1-DOF seated human with a seat-borne mass, vertical
role: occupant
length_unit: mm
parameters:
  m0: {value: 7.8, unit: kg, description: buttocks and legs (moves with the seat pan)}
  m1: {value: 43.4, unit: kg, description: upper body}
  k1: {value: 44130, unit: N/m}
  C1: {value: 1485, unit: N*s/m}
carried_masses:
  - {name: buttocks_legs, mass: m0, on: seat_pan, description: in rigid contact with the seat}
bodies:
  - {name: upper_body, mass: m1, dofs: [z], dof_names: [z1], cg: [0, 300]}
elements:
  - contact:
      name: s1
      point: upper_body
      to: seat_pan
      axes:
        - {name: z, axis: z, k: k1, c: C1, normal: true}
sites:
  seat_pan: {support_of: s1, description: seat surface}
