# Coermann (1962) one-DOF seated human, as printed in the thesis (Kumbhar 2013, section 1.3,
# Figure 1.1, which is missing from the text): the whole body as one mass on one
# spring-damper to the seat. Vertical only (the model has no fore-aft DOF).
part: coermann1
description: Coermann (1962) 1-DOF seated human, vertical
role: occupant
length_unit: mm
parameters:
  m1: {value: 56.8, unit: kg, description: whole body}
  k1: {value: 75000, unit: N/m, description: "body-seat stiffness (printed 75000 +- 28300)"}
  C1: {value: 3840, unit: N*s/m, description: "body-seat damping (printed 3840 +- 1007)"}
bodies:
  - {name: whole_body, mass: m1, dofs: [z], dof_names: [z1], cg: [0, 300]}
elements:
  - contact:
      name: s1
      point: whole_body
      to: seat_pan
      axes:
        - {name: z, axis: z, k: k1, c: C1, normal: true}
sites:
  seat_pan: {support_of: s1, description: seat surface under the body}
