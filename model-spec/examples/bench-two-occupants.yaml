# Part reuse with namespaces: two identical 14-DOF occupants side by side on one bench.
# The planar model cannot place them apart in y; it reads as two occupants in parallel,
# each on their own seat and backrest cushions, both cushion sets on one suspended frame
# (the bench) that carries both. `as:` prefixes every name a part defines (left_torso,
# left_K_h3, left_c3.h3, left_seat_pan, ...); `connect:` attaches what each occupant needs
# to its own cushions. The model's sites are the left occupant's (the right one's are
# removed by an edit: a model has one site per tag).
model: bench-two-occupants
description: "Two 14-DOF occupants on one suspended bench, each on their own cushions (38 DOF)"
parts:
  - file: ../parts/seat-suspension.yaml
  - file: ../parts/seat-cushions.yaml
    as: left
  - file: ../parts/seat-cushions.yaml
    as: right
  - file: ../parts/human.yaml
    as: left
    connect: {seat_pan: left_seat_pan, backrest: left_backrest}
  - file: ../parts/human.yaml
    as: right
    connect: {seat_pan: right_seat_pan, backrest: right_backrest}
    edit:
      remove_sites: [seat_pan, backrest, feet, head]

# The bench's suspension, shared by both occupants (SI bounds of thesis Table 5.2).
design:
  K_sv1: {min: 100, max: 20000}
  C_sv1: {min: 100, max: 10000}
