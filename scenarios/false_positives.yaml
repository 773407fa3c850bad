# False landmarks left in the map (paper section 6.2: the failing case): 15 % more landmarks
# than the mapping pipeline found, put at the world's facade corners, window and door supports
# and fence posts (where a mapping pipeline's false positives come from), one loop each way.
# Run: sws run scenarios/false_positives.yaml --out out/false_positives
name: false_positives
description: the mapped map plus 15 % false landmarks at pole-like distractors, one loop each way
world:
  spec: lehigh_loop
  seeds: [1]
map:
  source: pipeline
  trike_seed: 1
drive:
  route: loop
  directions: [forward, reverse]
  seed: 11
localization:
  landmark_fractions: [1.0]
  false_landmark_fraction: 0.15
  seeds: [1, 2]
