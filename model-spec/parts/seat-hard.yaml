# Case 1 - hard seat (thesis section 2.4.1): the body sits on the rigid seat frame, which
# moves with the floor (the ground, or a vehicle floor). No seat bodies.
part: seat
description: hard seat, no cushion, no suspension
role: seat
length_unit: mm
variables:
  backrest_angle_deg: 21
interfaces:
  seat_pan: {body: floor, description: rigid seat pan on the floor}
  backrest: {body: floor, angle_deg: $backrest_angle_deg, description: rigid backrest on the floor}
