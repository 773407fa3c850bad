# GPS alone against landmark localization (paper section 2, Fig. 2): three laps of the 80 m
# triangular park path lined with large trees and near tall facades, where GPS multipath is
# worst. The chair localizes on the world's poles (the trike's map of this park is off: 17 of its
# 19 poles are trees, whose crowns hide them from the satellite anchors, and the trike's GPS
# suffers the same multipath), and its own GPS fixes are scored against the truth beside it.
# Run: sws run scenarios/gps_triangle.yaml --out out/gps_triangle
name: gps_triangle
description: the chair's GPS alone against landmark localization on the Fig. 2 triangle, three laps
world:
  spec: gps_triangle
  seeds: [1]
map:
  source: ground_truth
drive:
  route: loop
  laps: 3
  directions: [forward]
  seed: 71
localization:
  landmark_fractions: [1.0, 0.5]
  seeds: [1, 2, 3]
