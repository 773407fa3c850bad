# Ten loops (paper section 6.3: over two days the chair drove the loop five times each way
# without losing its localization): ten drives of one lap, five counter-clockwise and five
# clockwise (seeds 21-30), on the mapped map with all and with half of its landmarks. About 10
# minutes and 4 GB of logs here.
# Run: sws run scenarios/ten_loops.yaml --out out/ten_loops
name: ten_loops
description: ten loops, five each way, on the mapped map with 100 % and 50 % of its landmarks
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
  landmark_fractions: [1.0, 0.5]
  seeds: [1]
