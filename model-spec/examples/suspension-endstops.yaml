# The Case 3 seat (case3-21) with the nonlinearities a real suspension seat has
# (docs/spec.md §2.6.1), written as an edit of the shipped suspension and a foam copy of
# the shipped cushions:
# - end-stops on the suspension's vertical axis 40 mm from the loaded equilibrium each way:
#   the suspension's stroke is 100 mm (limits in seat-suspension.yaml: travel +-50 mm), the
#   ride height is set to mid-stroke, and rubber buffers take the last 10 mm; the buffer is
#   linear at 200 kN/m (25x the 8 kN/m suspension spring, so the 10 mm of buffer carries
#   about 2 kN, three times the occupant's weight on the seat) with Hunt-Crossley damping;
# - 40 N of Coulomb friction in the linkage and damper (the order measured on scissor
#   suspensions, a few percent of the sprung weight);
# - a progressive foam cushion (parts/seat-cushions-foam.yaml): a force-deflection curve
#   (compression positive) stiffening from 18 kN/m at first contact (near the linear
#   K_cv1 = 20 kN/m of the thesis) to about 75 kN/m at 50 mm, the shape of seat-foam loading
#   curves; beyond the table it continues linearly with the end slopes.
model: suspension-endstops
description: "Case 3 at 21 deg with +-40 mm suspension end-stops, 40 N friction and a progressive cushion (20 DOF)"
parts:
  - file: ../parts/seat-suspension.yaml
    edit:
      parameters:
        K_stop: {value: 200, unit: kN/m, description: end-stop buffer stiffness}
        C_stop: {value: 50, unit: N*s/m, description: "buffer damping (Hunt-Crossley, at 1 mm)"}
        F_fric: {value: 40, unit: N, description: linkage and damper friction}
      remove: [suspension]
      elements:
        - contact:
            name: suspension
            point: seat
            to: floor
            axes:
              - {name: sh1, axis: x, k: K_sh1, c: C_sh1}
              - name: sv1
                axis: z
                k: K_sv1
                c: C_sv1
                stop: {compression: 40, rebound: 40, k: K_stop, exponent: 1, c: C_stop}
                friction: {force: F_fric}
  - file: parts/seat-cushions-foam.yaml
    set: {backrest_angle_deg: 21}
  - file: ../parts/human.yaml
