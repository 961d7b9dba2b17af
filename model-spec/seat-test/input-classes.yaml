# Seat-test input spectral classes: the platform's vertical acceleration PSD
#   G(f) = g0 |H_HP(f) H_LP(f)|^2,  |H_HP|^2 = (f/f_hp)^2n / (1 + (f/f_hp)^2n),
#                                   |H_LP|^2 = 1 / (1 + (f/f_lp)^2m)
# (Butterworth high- and low-pass filters of the stated orders), the unweighted r.m.s.
# target over the band, and the band it is measured over.
#
# Source: EN ISO 7096:2000 (earth-moving machinery, EM1-EM9), EN 13490:2001 (industrial
# trucks, IT1-IT4) and ISO 5007:2003 (agricultural tractors, AG1-AG3), as reproduced in a
# university vibration toolbox and transcribed in seatdyn issue 23. The standards' own text
# was not at hand; the second check made is internal: the band integral of every PSD
# (computed independently in numpy, 2e6-point trapezoid, docs/decisions.md "Seat-test
# input classes") against its r.m.s. column:
#   EM1 1.714 / 1.71   EM2 2.049 / 2.05   EM3 1.726 / 1.73   EM4 0.962 / 0.96
#   EM5 1.936 / 1.94   EM6 1.648 / 1.65   EM7 2.255 / 2.36 (!) EM8 1.049 / 1.05
#   EM9 1.631 / 1.63   IT1 1.575 / 1.58   IT4 1.591 / 1.59   AG1 2.255 / 2.26
#   AG2 1.938 / 1.94   AG3 1.738 / 1.74
# Every r.m.s. is its PSD's band integral rounded to 0.01 m/s^2 except EM7's: the printed
# 2.36 is 4.4 % above the 2.26 its PSD gives (and AG1, with the same PSD, prints 2.26). The
# PSD is taken as the definition: seatdyn synthesises the PSD and accepts an r.m.s. within
# +-5 % of the printed target, which EM7 meets at -4.4 %.
#
# Users may give their own table in this format (seat-test --classes FILE.yaml).
# `same_as` repeats another class (IT2 = EM8, IT3 = EM4).
classes:
  EM1: {high_pass: {order: 4, hz: 1.5}, low_pass: {order: 4, hz: 2.5}, g0: 2.82, rms: 1.71, band_hz: [0.89, 11.22]}
  EM2: {high_pass: {order: 4, hz: 1.5}, low_pass: {order: 4, hz: 3.0}, g0: 2.72, rms: 2.05, band_hz: [0.89, 11.22]}
  EM3: {high_pass: {order: 4, hz: 1.5}, low_pass: {order: 4, hz: 3.0}, g0: 1.93, rms: 1.73, band_hz: [0.89, 11.22]}
  EM4: {high_pass: {order: 4, hz: 1.5}, low_pass: {order: 4, hz: 3.0}, g0: 0.60, rms: 0.96, band_hz: [0.89, 11.22]}
  EM5: {high_pass: {order: 4, hz: 1.5}, low_pass: {order: 1, hz: 3.5}, g0: 1.11, rms: 1.94, band_hz: [0.89, 17.78]}
  EM6: {high_pass: {order: 2, hz: 6.5}, low_pass: {order: 2, hz: 9.0}, g0: 0.79, rms: 1.65, band_hz: [0.89, 17.78]}
  EM7: {high_pass: {order: 8, hz: 3.0}, low_pass: {order: 8, hz: 3.5}, g0: 9.25, rms: 2.36, band_hz: [0.89, 11.22]}
  EM8: {high_pass: {order: 4, hz: 3.0}, low_pass: {order: 2, hz: 3.0}, g0: 1.45, rms: 1.05, band_hz: [0.89, 17.78]}
  EM9: {high_pass: {order: 4, hz: 3.5}, low_pass: {order: 2, hz: 4.0}, g0: 2.10, rms: 1.63, band_hz: [0.89, 17.78]}
  IT1: {high_pass: {order: 4, hz: 4.5}, low_pass: {order: 2, hz: 5.0}, g0: 1.66, rms: 1.58, band_hz: [0.89, 17.78]}
  IT2: {same_as: EM8}
  IT3: {same_as: EM4}
  IT4: {high_pass: {order: 4, hz: 1.5}, low_pass: {order: 4, hz: 3.0}, g0: 1.64, rms: 1.59, band_hz: [0.89, 17.78]}
  AG1: {high_pass: {order: 8, hz: 3.0}, low_pass: {order: 8, hz: 3.5}, g0: 9.25, rms: 2.26, band_hz: [0.89, 11.22]}
  AG2: {high_pass: {order: 8, hz: 2.1}, low_pass: {order: 8, hz: 2.6}, g0: 7.22, rms: 1.94, band_hz: [0.89, 11.22]}
  AG3: {high_pass: {order: 8, hz: 1.95}, low_pass: {order: 8, hz: 2.45}, g0: 5.85, rms: 1.74, band_hz: [0.89, 11.22]}
