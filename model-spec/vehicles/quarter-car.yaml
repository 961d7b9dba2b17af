# A quarter-car vehicle under the seat (random road input, beyond the thesis).
#
# The road moves the tyre contact (the ground: x0 fore-aft, z0 elevation); the sprung mass
# is the cab floor the seat and the feet stand on (it provides the `floor` interface).
#
# Values are representative of a passenger car corner, not a particular vehicle: body
# bounce at about 1.1 Hz and wheel hop at about 12 Hz, the ranges given by Gillespie,
# Fundamentals of Vehicle Dynamics (SAE 1992), ch. 5 (ride: 1-1.5 Hz sprung, 10-12 Hz
# unsprung). The fore-aft springs (tyre longitudinal and suspension bushing compliance) keep
# the floor's fore-aft motion close to the road's below 10 Hz and make the model well posed.
part: vehicle
description: quarter car (sprung and unsprung point masses, suspension and tyre)
role: vehicle
length_unit: mm
parameters:
  m_body: {value: 300, unit: kg, description: sprung mass (a quarter of the car body) carrying the seat}
  m_wheel: {value: 40, unit: kg, description: "unsprung mass (wheel, hub, half the axle)"}
  K_susp: {value: 20000, unit: N/m, description: suspension spring (wheel rate)}
  C_susp: {value: 1500, unit: N*s/m, description: suspension damper}
  K_tyre: {value: 200000, unit: N/m, description: tyre vertical stiffness}
  C_tyre: {value: 100, unit: N*s/m, description: tyre vertical damping}
  K_susp_x: {value: 500000, unit: N/m, description: suspension fore-aft (bushing) stiffness}
  C_susp_x: {value: 2000, unit: N*s/m}
  K_tyre_x: {value: 200000, unit: N/m, description: tyre longitudinal stiffness}
  C_tyre_x: {value: 200, unit: N*s/m}
bodies:
  - {name: body, mass: m_body, dof_names: [x_body, z_body], cg: [0, -300]}
  - {name: wheel, mass: m_wheel, dof_names: [x_wheel, z_wheel], cg: [0, -600]}
interfaces:
  floor: {body: body, description: the cab floor}
elements:
  - contact:
      name: tyre
      point: wheel
      to: ground
      axes:
        - {name: x, axis: x, k: K_tyre_x, c: C_tyre_x}
        - {name: z, axis: z, k: K_tyre, c: C_tyre}
  - contact:
      name: suspension_car
      point: body
      to: wheel
      axes:
        - {name: x, axis: x, k: K_susp_x, c: C_susp_x}
        - {name: z, axis: z, k: K_susp, c: C_susp}
sites:
  floor: {point: body, description: the cab floor the seat is bolted to (SEAT reference)}
