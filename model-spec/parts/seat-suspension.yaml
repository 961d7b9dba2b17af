# Case 3 - the seat frame rides on a suspension (thesis section 2.4.3, Table 2.3).
part: suspension
description: suspended seat frame
role: seat
length_unit: mm
parameters:
  m_st: {value: 4, unit: kg, description: seat mass}
  K_sh1: {value: 80000, unit: N/m, description: suspension horizontal stiffness}
  C_sh1: {value: 8000, unit: N*s/m}
  K_sv1: {value: 8000, unit: N/m, description: suspension vertical stiffness}
  C_sv1: {value: 800, unit: N*s/m}
bodies:
  - {name: seat, mass: m_st, dof_names: [x_st, z_st], cg: [0, -80]}
interfaces:
  seat_frame: {body: seat}
elements:
  - contact:
      name: suspension
      point: seat
      to: floor
      axes:
        - {name: sh1, axis: x, k: K_sh1, c: C_sh1}
        - {name: sv1, axis: z, k: K_sv1, c: C_sv1}

# Design limits (docs/optimisation.md): a 1.6 Hz passive suspension sags about 100 mm and is
# centred by its ride-height adjustment; its stroke is 100 mm, so the travel is +-50 mm.
limits:
  suspension.sv1: {static_mm: 100, travel_mm: 50}
  suspension.sh1: {static_mm: 100, travel_mm: 50}
