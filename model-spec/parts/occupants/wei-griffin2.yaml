# Wei & Griffin (1998) two-DOF seated human, as printed in the thesis (section 1.3,
# Figure 1.5, missing from the text). Buttocks and legs (m0) are in rigid contact with the
# seat and move with the seat pan. seatdyn's reading of the missing figure: both moving
# masses stand on the seat-borne mass, each on its own spring-damper (the arrangement of
# Wei & Griffin's paper; the thesis's labels "body" for m1 and "head" for m2 are kept).
# docs/decisions.md gives the reasons and the one-line edit for the series reading.
part: wei_griffin2
description: Wei & Griffin (1998) 2-DOF seated human with a seat-borne mass, vertical
role: occupant
length_unit: mm
parameters:
  m0: {value: 6.7, unit: kg, description: buttocks and legs (moves with the seat pan)}
  m1: {value: 33.4, unit: kg, description: body}
  m2: {value: 10.7, unit: kg, description: head (the thesis's label)}
  k1: {value: 35776, unit: N/m}
  C1: {value: 761, unit: N*s/m}
  k2: {value: 38374, unit: N/m}
  C2: {value: 458, unit: N*s/m}
carried_masses:
  - {name: buttocks_legs, mass: m0, on: seat_pan, description: in rigid contact with the seat}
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
      to: seat_pan
      axes:
        - {name: z, axis: z, k: k2, c: C2, normal: true}
sites:
  seat_pan: {support_of: [s1, s2], description: "seat surface: both sets rest on the seat-borne mass"}
  head: {point: head}
