# Landmark dropout (paper section 6.2, Fig. 16): the chair drives the lehigh_loop once on the
# map the mapping pipeline built from one trike lap, localizing with 100, 75, 50 and 25 % of its
# landmarks (a different random half, quarter, ... for each seed). The 1D error is the paper's:
# at 30 reference poles per run, the localized distance to the map's pole minus the true one.
# Run: sws run scenarios/localization_dropout.yaml --out out/dropout
name: localization_dropout
description: 1D localization error with 100, 75, 50 and 25 % of the mapped landmarks (Fig. 16)
world:
  spec: lehigh_loop
  seeds: [1]
map:
  source: pipeline
  trike_seed: 1
drive:
  robot: wheelchair
  route: loop
  laps: 1
  directions: [forward]
  seed: 1
localization:
  landmark_fractions: [1.0, 0.75, 0.5, 0.25]
  seeds: [1, 2, 3]
