# Suggs et al. (1969) seated human, as printed in the thesis (section 1.3, Figure 1.6,
# missing from the text): lower torso (m1) on the seat, upper torso (m2) joined to it by a
# spring-damper set (k2, C2) "selected infinite", head (m3) on the upper torso. The rigid
# link merges the two torso masses: the upper torso is carried by the lower torso, leaving
# two moving masses (the model's "three DOF" count the seat's mass m0, which here is the
# seat model's).
part: suggs3
description: Suggs et al. (1969) seated human, rigid torso link, vertical
role: occupant
length_unit: mm
parameters:
  m1: {value: 15.3, unit: kg, description: lower torso}
  m2: {value: 36, unit: kg, description: upper torso (rigidly joined to the lower torso)}
  m3: {value: 5.5, unit: kg, description: head}
  k1: {value: 40900, unit: N/m, description: "lower torso-seat (printed 40900 +- 22700)"}
  C1: {value: 2806, unit: N*s/m}
  k3: {value: 74300, unit: N/m, description: "head-upper torso (printed 74300 +- 17400)"}
  C3: {value: 318, unit: N*s/m, description: "printed 318 +- 42"}
bodies:
  - {name: lower_torso, mass: m1, dofs: [z], dof_names: [z1], cg: [0, 150]}
  - {name: head, mass: m3, dofs: [z], dof_names: [z3], cg: [0, 700]}
carried_masses:
  - {name: upper_torso, mass: m2, on: lower_torso, description: "k2, C2 infinite: moves with the lower torso"}
elements:
  - contact:
      name: s1
      point: lower_torso
      to: seat_pan
      axes:
        - {name: z, axis: z, k: k1, c: C1, normal: true}
  - contact:
      name: s3
      point: head
      to: lower_torso
      axes:
        - {name: z, axis: z, k: k3, c: C3}
sites:
  seat_pan: {support_of: s1, description: seat surface}
  head: {point: head}
