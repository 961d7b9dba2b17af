# The damping test's load (ISO 7096 / ISO 10326-1): a 75 kg inert mass secured on the seat
# pan in place of the test person. A rigid point mass welded to whatever provides the
# `seat_pan` interface (the cushion, on a cushioned seat), so the seat's own springs,
# dampers and laws carry it and the seat-pan site measures its acceleration.
# `seatdyn seat-test` composes it with the model's `role: seat` parts for the damping test.
part: inert_mass
description: 75 kg inert mass on the seat pan (damping test)
role: occupant
length_unit: mm
parameters:
  m_inert: {value: 75, unit: kg, description: inert test mass}
bodies:
  - {name: inert_mass, mass: m_inert, dof_names: [x_im, z_im], cg: [0, 0], points: {base: [0, 0]}}
joints:
  - weld: {name: inert_mass_on_seat, at: inert_mass.base, to: seat_pan}
sites:
  seat_pan: {point: inert_mass, description: the inert mass (the seat-pan accelerometer under it)}
