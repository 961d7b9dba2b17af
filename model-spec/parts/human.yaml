# The 14-DOF planar seated human of Liang & Chiang (2008), as used in the thesis
# (Kumbhar 2013, section 2.3, Figure 2.1). Geometry: Table 2.1 (21 deg backrest posture).
# Parameters: Tables 2.1 and 2.2.
#
# The human offers nothing to other parts; it needs three interfaces from the seat:
#   floor     - where the feet rest (defaults to the ground when no part provides it)
#   seat_pan  - what the thighs (c1) and the pelvis (c2) sit on
#   backrest  - what the torso (c3) leans on; its frame angle is the backrest angle
part: human
description: 14-DOF seated human (5 bodies, bushings at 4 joints, contacts at seat and backrest, viscera on two inclined springs)
role: occupant
length_unit: mm

parameters:
  m1: {value: 20.3, unit: kg, description: thighs with legs and feet}
  I1: {value: 1.16, unit: kg*m^2}
  m2: {value: 11, unit: kg, description: pelvis}
  I2: {value: 0.68, unit: kg*m^2}
  m3: {value: 19.87, unit: kg, description: torso}
  I3: {value: 1.53, unit: kg*m^2}
  m4: {value: 7.25, unit: kg, description: head}
  I4: {value: 0.402, unit: kg*m^2}
  m5: {value: 12.9, unit: kg, description: viscera (translations only)}
  K_h1: {value: 614, unit: N/m, description: horizontal stiffness of body 1 at the seat}
  K_v1: {value: 16710, unit: N/m, description: vertical stiffness of body 1 at the seat}
  K_h2: {value: 905, unit: N/m}
  K_v2: {value: 121300, unit: N/m}
  K_h3: {value: 17200, unit: N/m, description: torso stiffness normal to the backrest (see docs/thesis-errata.md)}
  K_v3: {value: 2300, unit: N/m, description: torso stiffness along the backrest}
  K_h5: {value: 1930, unit: N/m}
  K_v5: {value: 18370, unit: N/m}
  K_1: {value: 23550, unit: N/m, description: joint 1 (feet on floor) translational stiffness}
  K_2: {value: 6400, unit: N/m}
  K_3: {value: 299, unit: N/m}
  K_4: {value: 113700, unit: N/m}
  K_r1: {value: 220, unit: N*m/rad}
  K_r2: {value: 162, unit: N*m/rad}
  K_r3: {value: 328, unit: N*m/rad}
  K_r4: {value: 915, unit: N*m/rad}
  C_h1: {value: 14, unit: N*s/m}
  C_v1: {value: 8010, unit: N*s/m}
  C_h2: {value: 15, unit: N*s/m}
  C_v2: {value: 47, unit: N*s/m}
  C_h3: {value: 334.5, unit: N*s/m}
  C_v3: {value: 154, unit: N*s/m}
  C_h5: {value: 79, unit: N*s/m}
  C_v5: {value: 197, unit: N*s/m}
  C_1: {value: 154, unit: N*s/m}
  C_2: {value: 61, unit: N*s/m}
  C_3: {value: 1790, unit: N*s/m}
  C_4: {value: 66, unit: N*s/m}
  C_r1: {value: 104, unit: N*m*s/rad}
  C_r2: {value: 30, unit: N*m*s/rad}
  C_r3: {value: 724, unit: N*m*s/rad}
  C_r4: {value: 340, unit: N*m*s/rad}

# Joint J_i is listed in Table 2.1 on the row of body i: it joins body i to body i-1
# (J1 joins the thighs/feet to the floor).
bodies:
  - name: thighs
    description: body 1 - thighs, legs and feet
    mass: m1
    inertia: I1
    dof_names: [x1, z1, th1]
    cg: [133, 70]
    points:
      J1: [329, 52]
      c1: [133, 0]
  - name: pelvis
    description: body 2
    mass: m2
    inertia: I2
    dof_names: [x2, z2, th2]
    cg: [-23, 97]
    points:
      J2: [-17, 84]
      c2: [-19, 0]
  - name: torso
    description: body 3
    mass: m3
    inertia: I3
    dof_names: [x3, z3, th3]
    cg: [-152.3, 471.6]
    points:
      J3: [-84, 139]
      c3: [-147.3, 379.3]
  - name: head
    description: body 4
    mass: m4
    inertia: I4
    dof_names: [x4, z4, th4]
    cg: [-161.5, 720.9]
    points:
      J4: [-187.6, 620.9]
  - name: viscera
    description: body 5 - a point mass hung on two inclined springs at its CG
    mass: m5
    dof_names: [x5, z5]
    cg: [-65.9, 250.9]

elements:
  - bushing: {name: J1, at: thighs.J1, to: floor, k: K_1, c: C_1, kr: K_r1, cr: C_r1}
  - bushing: {name: J2, at: pelvis.J2, to: thighs, k: K_2, c: C_2, kr: K_r2, cr: C_r2}
  - bushing: {name: J3, at: torso.J3, to: pelvis, k: K_3, c: C_3, kr: K_r3, cr: C_r3}
  - bushing: {name: J4, at: head.J4, to: torso, k: K_4, c: C_4, kr: K_r4, cr: C_r4}
  - contact:
      name: c1
      point: thighs.c1
      to: seat_pan
      axes:
        - {name: h1, axis: x, k: K_h1, c: C_h1, weighting: Wd}
        - {name: v1, axis: z, k: K_v1, c: C_v1, weighting: Wk, normal: true}
  - contact:
      name: c2
      point: pelvis.c2
      to: seat_pan
      axes:
        - {name: h2, axis: x, k: K_h2, c: C_h2, weighting: Wd}
        - {name: v2, axis: z, k: K_v2, c: C_v2, weighting: Wk, normal: true}
  # Backrest frame: x is the backrest normal (cos a, sin a), z runs along the backrest.
  # As in the thesis's printed matrices, K_h3 acts along the normal and K_v3 along the
  # backrest. The thesis text and eq. 2.8-2.9 say the opposite; to use that reading swap
  # `axis: x` and `axis: z` below (docs/thesis-errata.md).
  - contact:
      name: c3
      point: torso.c3
      to: backrest
      axes:
        - {name: h3, axis: x, k: K_h3, c: C_h3, weighting: Wc, normal: true}
        - {name: v3, axis: z, k: K_v3, c: C_v3, weighting: Wc}
  # Viscera springs act along fixed lines through G5 (the printed moment arms are those of
  # lines through G5). Figure 2.2, which gave the angles, is missing from the text; the
  # angles are recovered from the printed direction cosines (cos^2 b = 0.1079,
  # sin b cos b = 0.3102; cos^2 g = 0.8719, sin g cos g = 0.3341). The axes are expressed in
  # the viscera frame so that they turn with the trunk when a posture rotates it.
  - inclined_spring: {name: v5, from: viscera, to: pelvis, frame: viscera, angle_deg: -70.827, k: K_v5, c: C_v5, weighting: Wk}
  - inclined_spring: {name: h5, from: viscera, to: torso, frame: viscera, angle_deg: 20.965, k: K_h5, c: C_h5, weighting: Wd}

postures:
  upright:
    description: >
      Thesis section 3.3.2 (vertical backrest): the torso is rotated 21 deg clockwise about
      J3; the head is moved with the neck (J4 stays on the torso) keeping its own
      orientation. seatdyn rotates the viscera with the torso (it sits in the trunk), so the
      viscera springs become near-horizontal (h5) and near-vertical (v5), as their names say.
    steps:
      - rotate: {bodies: [torso, viscera], about: torso.J3, angle_deg: -21}
      - translate: {bodies: [head], attach: head.J4, to: torso}

# Measurement sites (ISO 2631-1 channels, seat-to-head transmissibility): the seat surface
# under the pelvis, the backrest surface behind the torso, the floor under the feet, and
# the head's centre of gravity.
sites:
  seat_pan: {support_of: [c2, c1], description: "seat surface: under the pelvis (c2, the channel point) and the thighs (c1)"}
  backrest: {support_of: c3, description: backrest surface behind the torso}
  feet: {support_of: J1, description: floor under the feet}
  head: {point: head, description: head centre of gravity}
