# A pitch-plane half car under the seat: the road reaches the cab through a front and a
# rear axle, two named inputs that see the same road profile a wheelbase apart
# (`seatdyn ride --vehicle model-spec/examples/parts/half-car.yaml`, or `half-car-seat.yaml`).
#
# Values are representative of a light commercial vehicle, not a particular one: wheelbase
# 2.8 m, body bounce near 1.2 Hz and pitch near 1.4 Hz, wheel hop near 11 Hz (the ranges of
# Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 5). The seat stands 0.4 m ahead
# of the cab's centre of gravity, so the cab's pitch moves it too.
part: half_car
description: pitch-plane half car (rigid cab, two axles) with front and rear road inputs
role: vehicle
length_unit: mm
parameters:
  m_cab:  {value: 900, unit: kg, description: sprung mass (cab and chassis)}
  I_cab:  {value: 1400, unit: kg*m^2, description: cab pitch inertia about its CG}
  m_af:   {value: 70, unit: kg, description: front axle (unsprung)}
  m_ar:   {value: 90, unit: kg, description: rear axle (unsprung)}
  K_sf:   {value: 45000, unit: N/m, description: front suspension (both wheels)}
  C_sf:   {value: 3500, unit: N*s/m}
  K_sr:   {value: 55000, unit: N/m, description: rear suspension (both wheels)}
  C_sr:   {value: 4000, unit: N*s/m}
  K_t:    {value: 400000, unit: N/m, description: "tyres of one axle (vertical)"}
  C_t:    {value: 200, unit: N*s/m}
  K_x:    {value: 500000, unit: N/m, description: fore-aft compliance of the cab on the road}
  C_x:    {value: 3000, unit: N*s/m}
bodies:
  - name: cab
    mass: m_cab
    inertia: I_cab
    dof_names: [x_cab, z_cab, th_cab]
    cg: [-400, -300]
    points:
      front: [1300, -300]
      rear: [-1500, -300]
      seat_mount: [0, -80]
  - {name: axle_f, mass: m_af, dofs: [z], dof_names: [z_af], cg: [1300, -600]}
  - {name: axle_r, mass: m_ar, dofs: [z], dof_names: [z_ar], cg: [-1500, -600]}
inputs:
  z_front: {kind: displacement, ground: road_front, axis: z, at: [1300, -900], description: road under the front axle}
  z_rear:  {kind: displacement, ground: road_rear, axis: z, at: [-1500, -900], description: road under the rear axle}
interfaces:
  floor: {body: cab, description: the cab floor}
elements:
  - contact:
      name: tyre_f
      point: axle_f
      to: road_front
      axes: [{name: z, axis: z, k: K_t, c: C_t}]
  - contact:
      name: tyre_r
      point: axle_r
      to: road_rear
      axes: [{name: z, axis: z, k: K_t, c: C_t}]
  - contact:
      name: susp_f
      point: cab.front
      to: axle_f
      axes: [{name: z, axis: z, k: K_sf, c: C_sf}]
  - contact:
      name: susp_r
      point: cab.rear
      to: axle_r
      axes: [{name: z, axis: z, k: K_sr, c: C_sr}]
  - contact:
      name: drive
      point: cab
      to: road_rear
      axes: [{name: x, axis: x, k: K_x, c: C_x}]
sites:
  floor: {point: cab.seat_mount, description: the cab floor under the seat (SEAT reference)}
