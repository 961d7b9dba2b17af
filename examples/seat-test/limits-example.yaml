# An example of the `seatdyn seat-test --limits` format, NOT an official acceptance value:
# the standards' limits (EN ISO 7096 Table 1, EN 13490, ISO 5007) are not public here, so
# seatdyn ships none. Per input class: the largest SEAT (a ratio, 1.0 = 100 %) and the
# largest damping-test transmissibility you accept; either may be left out (pass is then
# null for it).
EM6: {seat_value: 0.7, damping_transmissibility: 2.0}
EM3: {seat_value: 0.8}
