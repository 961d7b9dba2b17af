# The shipped seat and backrest cushions (model-spec/parts/seat-cushions.yaml) with the seat
# cushion's vertical spring K_cv1 replaced by a measured-style foam curve (docs/spec.md
# §2.6.1): compression positive, 18 kN/m at first contact (near the thesis's linear 20 kN/m)
# stiffening to about 75 kN/m at 50 mm, the progressive shape of seat-foam loading curves;
# linear beyond the table with its end slopes. Everything else is the shipped part.
#
# Cushions are point masses (x, z only); their `cg` is used for drawings only.
part: cushions
description: seat cushion and backrest cushion
role: seat
length_unit: mm
variables:
  backrest_angle_deg: 21
parameters:
  m_c: {value: 3, unit: kg, description: seat cushion mass}
  m_bc: {value: 3, unit: kg, description: backrest cushion mass (printed m_ci in Table 2.3)}
  K_ch1: {value: 40000, unit: N/m, description: seat cushion horizontal stiffness}
  C_ch1: {value: 1600, unit: N*s/m}
  C_cv1: {value: 800, unit: N*s/m}
  K_ch2: {value: 20000, unit: N/m, description: backrest cushion stiffness normal to the backrest}
  C_ch2: {value: 1500, unit: N*s/m}
  K_cv2: {value: 10000, unit: N/m, description: backrest cushion stiffness along the backrest}
  C_cv2: {value: 1000, unit: N*s/m}
bodies:
  - {name: cushion, mass: m_c, dof_names: [x_c, z_c], cg: [57, -20]}
  - {name: backrest_cushion, mass: m_bc, dof_names: [x_bc, z_bc], cg: [-170, 385]}
interfaces:
  seat_pan: {body: cushion}
  backrest: {body: backrest_cushion, angle_deg: $backrest_angle_deg}
elements:
  - contact:
      name: cushion
      point: cushion
      to: seat_frame
      frame: world
      axes:
        - {name: ch1, axis: x, k: K_ch1, c: C_ch1}
        - name: cv1
          axis: z
          c: C_cv1
          normal: true
          curve: {deflection: [0, 10, 20, 30, 40, 50], force: [0, 180, 400, 700, 1150, 1900]}
  # Same convention as the torso contact: "h" along the backrest normal.
  - contact:
      name: backrest_cushion
      point: backrest_cushion
      to: seat_frame
      frame: backrest
      axes:
        - {name: ch2, axis: x, k: K_ch2, c: C_ch2, normal: true}
        - {name: cv2, axis: z, k: K_cv2, c: C_cv2}

# Design limits (docs/optimisation.md): a seat cushion or a backrest cushion compressed by
# more than 40 mm bottoms out.
limits:
  cushion.cv1: {static_mm: 40, travel_mm: 40}
  cushion.ch1: {travel_mm: 40}
  backrest_cushion.ch2: {static_mm: 40}
  backrest_cushion.cv2: {static_mm: 40}
