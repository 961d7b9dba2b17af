part: tilting_plate
description: >-
  A box resting on a plate that tilts about a hinge: the box's contact axes turn with the
  plate, a spring-damper acts along the line between its two ends, an inclined spring
  along a fixed line (tests/statics.rs: every kind of line under finite rotation).
length_unit: mm
parameters:
  m_p: {value: 5, unit: kg}
  I_p: {value: 0.2, unit: kg*m^2}
  K_h: {value: 200000, unit: N/m}
  C_h: {value: 200, unit: N*s/m}
  K_hr: {value: 150, unit: N*m/rad}
  K_i: {value: 8000, unit: N/m}
  m_box: {value: 20, unit: kg}
  K_n: {value: 30000, unit: N/m}
  C_n: {value: 300, unit: N*s/m}
  K_t: {value: 10000, unit: N/m}
  K_s: {value: 5000, unit: N/m}
bodies:
  - name: plate
    mass: m_p
    inertia: I_p
    dof_names: [xp, zp, thp]
    cg: [0, 0]
    points:
      hinge: [-200, 0]
      seat: [100, 0]
      strut: [250, 0]
  - {name: box, mass: m_box, dof_names: [xbox, zbox], cg: [100, 0]}
elements:
  - bushing: {name: H, at: plate.hinge, to: ground, k: K_h, c: C_h, kr: K_hr}
  - inclined_spring: {name: prop, from: plate.strut, to: ground, angle_deg: 60, k: K_i}
  - contact:
      name: rest
      point: box
      to: plate
      axes:
        - {name: t, axis: x, k: K_t}
        - {name: n, axis: z, k: K_n, c: C_n, normal: true}
  - spring_damper: {name: tie, from: box, to: plate.hinge, k: K_s}
