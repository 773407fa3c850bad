# Covered parking meters (paper section 6.3, Fig. 17): the map is made with the meters bare; when
# the chair drives, ten consecutive meters are covered by bags, which changes what the lidar sees
# of them (their signature and shape). One loop each way, on the mapped map with all and with half
# of its landmarks.
# Run: sws run scenarios/covered_meters.yaml --out out/covered_meters
name: covered_meters
description: ten parking meters bagged after mapping, one loop each way, 100 % and 50 % of the landmarks
world:
  spec: lehigh_loop
  seeds: [1]
map:
  source: pipeline
  trike_seed: 1
drive:
  route: loop
  directions: [forward, reverse]
  seed: 41
  world_changes:
    bagged_meters: 10
localization:
  landmark_fractions: [1.0, 0.5]
  seeds: [1, 2]
