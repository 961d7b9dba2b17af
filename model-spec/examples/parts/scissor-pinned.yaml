# A scissor-link seat suspension with ideal joints (docs/spec.md §2.10): two crossed links
# between a base frame (on the cab floor mounts) and the seat top. Link `a` pivots on the
# base at the rear and rolls under the top at the front; link `b` pivots under the top at
# the rear and rolls on the base at the front; the links are pinned together at their
# middles. The mechanism leaves the top one motion relative to the base (up-down, staying
# level); a vertical spring and damper between base and top carry the seat.
part: scissor
description: scissor-link seat suspension, pins and rollers as ideal joints
role: seat
length_unit: mm
variables:
  low: 40                     # height of the base pivots and rollers
  high: 220                   # height of the top pivots and rollers
  half: 150                   # half the pivot-to-roller spacing
parameters:
  m_base: {value: 8, unit: kg, description: base frame}
  I_base: {value: 0.1, unit: kg*m^2}
  K_mount: {value: 20000, unit: kN/m, description: "floor mounts of the base (each, x and z)"}
  C_mount: {value: 2000, unit: N*s/m}
  m_top: {value: 10, unit: kg, description: seat top (frame and pan)}
  I_top: {value: 0.15, unit: kg*m^2}
  m_link: {value: 1.5, unit: kg, description: one scissor link}
  I_link: {value: 0.0153, unit: kg*m^2, description: "m L^2 / 12, L = 350 mm"}
  K_s: {value: 12000, unit: N/m, description: suspension spring (vertical)}
  C_s: {value: 800, unit: N*s/m, description: suspension damper (vertical)}
bodies:
  - name: base
    mass: m_base
    inertia: I_base
    dof_names: [x_base, z_base, th_base]
    cg: [0, 20]
    points:
      mount_r: [-$half - 50, 0]
      mount_f: [$half + 50, 0]
      pivot: [-$half, $low]
      rail: [$half, $low]
      spring: [0, $low]
  - name: top
    mass: m_top
    inertia: I_top
    dof_names: [x_top, z_top, th_top]
    cg: [0, $high + 20]
    points:
      pivot: [-$half, $high]
      rail: [$half, $high]
      spring: [0, $high]
  - name: link_a
    mass: m_link
    inertia: I_link
    dof_names: [x_a, z_a, th_a]
    cg: [0, ($low + $high) / 2]
    points:
      lower: [-$half, $low]
      upper: [$half, $high]
  - name: link_b
    mass: m_link
    inertia: I_link
    dof_names: [x_b, z_b, th_b]
    cg: [0, ($low + $high) / 2]
    points:
      upper: [-$half, $high]
      lower: [$half, $low]
interfaces:
  seat_pan: {body: top}
joints:
  - pin: {name: a_base, at: link_a.lower, to: base.pivot}
  - slider: {name: a_top, at: link_a.upper, to: top.rail, axis: x, frame: top, rotation: free}
  - pin: {name: b_top, at: link_b.upper, to: top.pivot}
  - slider: {name: b_base, at: link_b.lower, to: base.rail, axis: x, frame: base, rotation: free}
  - pin: {name: middle, at: link_b.cg, to: link_a}
elements:
  - bushing: {name: mount_r, at: base.mount_r, to: floor, k: K_mount, c: C_mount}
  - bushing: {name: mount_f, at: base.mount_f, to: floor, k: K_mount, c: C_mount}
  - spring_damper: {name: spring, from: top.spring, to: base.spring, k: K_s, c: C_s}
limits:
  spring: {static_mm: 60, travel_mm: 40}
design:
  K_s: {min: 2000, max: 60000}
  C_s: {min: 100, max: 5000}
