part: pendulum
description: >-
  A rigid bar pivoted on a stiff bushing at the origin, held by a rotational spring; its
  CG is at ($cg_x, $cg_z) mm from the pivot. Closed forms for the statics under gravity
  (tests/statics.rs).
length_unit: mm
variables:
  cg_x: 500
  cg_z: 0
  k_rot: 80
parameters:
  m_b: {value: 10, unit: kg}
  I_b: {value: 0.4, unit: kg*m^2}
  K_p: {value: 1e9, unit: N/m}
  C_p: {value: 100, unit: N*s/m}
  K_r: {value: $k_rot, unit: N*m/rad}
  C_r: {value: 5, unit: N*m*s/rad}
bodies:
  - name: bar
    mass: m_b
    inertia: I_b
    dof_names: [xb, zb, thb]
    cg: [$cg_x, $cg_z]
    points:
      pivot: [0, 0]
elements:
  - bushing: {name: P, at: bar.pivot, to: ground, k: K_p, c: C_p, kr: K_r, cr: C_r}
