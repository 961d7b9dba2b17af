#!/bin/sh
# Wall and CPU time of the whole EM6 seat test of case3-21 (issue 23 "Performance"): two
# persons x three runs of 64 s (+16 s lead-in) and the damping sweep, linear and with the
# end-stops, friction and foam curve of model-spec/examples/suspension-endstops.yaml.
# Run from the repository root after `cargo build --release -p seatdyn-cli`.
set -e
BIN=${SEATDYN_BIN:-target/release/seatdyn}
for model in case3-21 model-spec/examples/suspension-endstops.yaml; do
  for i in 1 2 3; do
    /usr/bin/time -f "$model run $i: %e s wall, %U s user" "$BIN" seat-test "$model" --class EM6 --json >/dev/null
  done
done
