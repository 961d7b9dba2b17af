# Thesis future work 2 (section 6.2): the feet are not fixed to the floor but stand in
# elastic shoes. case3-21 with a shoe under the feet, written as an edit of the shipped
# human (not a copy): a shoe body (a point mass at the ankle joint J1) on an elastic sole,
# and the human's feet joint J1 re-targeted from the floor to the shoe. Coordinates in an
# edit are in the edited part's length unit (mm for human.yaml).
model: case3-21-shoes
description: "Case 3 at 21 deg with elastic shoes between the feet and the floor (22 DOF)"
parts:
  - file: ../parts/seat-suspension.yaml
  - file: ../parts/seat-cushions.yaml
    set: {backrest_angle_deg: 21}
  - file: ../parts/human.yaml
    edit:
      parameters:
        m_shoe: {value: 1.0, unit: kg, description: a pair of shoes}
        K_sole_v: {value: 300, unit: kN/m, description: "soles of the pair, vertical"}
        C_sole_v: {value: 300, unit: N*s/m}
        K_sole_h: {value: 150, unit: kN/m, description: "soles of the pair, fore-aft (shear)"}
        C_sole_h: {value: 150, unit: N*s/m}
      bodies:
        - {name: shoe, mass: m_shoe, dof_names: [x_shoe, z_shoe], cg: [329, 52]}
      retarget:
        J1: {to: shoe}
      elements:
        - contact:
            name: sole
            point: shoe
            to: floor
            axes:
              - {name: v, axis: z, k: K_sole_v, c: C_sole_v}
              - {name: h, axis: x, k: K_sole_h, c: C_sole_h}
      sites:
        feet: {support_of: sole, description: floor under the shoes}

# The thesis's optimisation problem (Table 5.2), as in case3-21.
design:
  K_sh1: {min: 2000, max: 100000}
  C_sh1: {min: 100, max: 10000}
  K_sv1: {min: 100, max: 10000}
  C_sv1: {min: 100, max: 5000}
  K_ch1: {min: 1000, max: 50000}
  C_ch1: {min: 100, max: 2500}
  K_cv1: {min: 1000, max: 30000}
  C_cv1: {min: 100, max: 5000}
  K_ch2: {min: 1000, max: 25000}
  C_ch2: {min: 100, max: 3000}
  K_cv2: {min: 1000, max: 50000}
  C_cv2: {min: 100, max: 3000}
