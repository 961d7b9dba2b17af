# Case 2 - the cushions sit on a seat frame bolted to the floor (the ground, or a vehicle floor).
part: seat_frame
description: rigid seat frame (no suspension)
role: seat
length_unit: mm
interfaces:
  seat_frame: {body: floor}
