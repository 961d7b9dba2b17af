# A rigid occupant (one body: mass, pitch inertia) resting on a seat cushion with two
# vertical contacts (buttocks and thighs) and a fore-aft one: the simplest occupant that
# loads a suspension realistically (the whole body moves as one below ~4 Hz).
part: rigid_occupant
description: rigid seated occupant on a cushion (x, z, pitch)
role: occupant
length_unit: mm
variables:
  seat_height: 260            # the seat_pan surface the cushion rests on
parameters:
  m_occ: {value: 75, unit: kg, description: occupant mass on the seat}
  I_occ: {value: 6, unit: kg*m^2, description: pitch inertia about the CG}
  K_cz: {value: 60, unit: kN/m, description: "cushion, vertical (each of two contacts)"}
  C_cz: {value: 900, unit: N*s/m}
  K_cx: {value: 40, unit: kN/m, description: "cushion, fore-aft"}
  C_cx: {value: 600, unit: N*s/m}
bodies:
  - name: occupant
    mass: m_occ
    inertia: I_occ
    dof_names: [x_occ, z_occ, th_occ]
    cg: [40, $seat_height + 320]
    points:
      buttocks: [-80, $seat_height]
      thighs: [160, $seat_height]
elements:
  - contact:
      name: cushion_rear
      point: occupant.buttocks
      to: seat_pan
      axes:
        - {name: v, axis: z, k: K_cz, c: C_cz}
        - {name: h, axis: x, k: K_cx, c: C_cx}
  - contact:
      name: cushion_front
      point: occupant.thighs
      to: seat_pan
      axes:
        - {name: v, axis: z, k: K_cz, c: C_cz}
sites:
  seat_pan: {support_of: [cushion_rear, cushion_front], description: seat surface}
  head: {point: occupant.cg, description: the rigid body's CG stands in for the head}
