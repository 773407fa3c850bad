# Ten loops with false landmarks left in the map (paper section 6.2's failing case, driven as
# section 6.3's ten loops): the drives of ten_loops.yaml (seeds 21-30, five each way) localized
# on the mapped map plus the 15 % false landmarks of false_positives.yaml (the same ones: they
# are drawn from the trike's seed). About 10 minutes and 4 GB of logs here.
# Run: sws run scenarios/ten_loops_false_positives.yaml --out out/ten_loops_false_positives
name: ten_loops_false_positives
description: ten loops, five each way, on the mapped map plus 15 % false landmarks
world:
  spec: lehigh_loop
  seeds: [1]
map:
  source: pipeline
  trike_seed: 1
drive:
  route: loop
  laps: 1
  directions: [forward, forward, forward, forward, forward, reverse, reverse, reverse, reverse, reverse]
  seed: 21
localization:
  landmark_fractions: [1.0]
  false_landmark_fraction: 0.15
  seeds: [1]
