# The map goes stale (paper section 7): after mapping, ten trees beside the loop are cut down, ten
# new ones are planted at least 2 m from any pole, and one tree is swapped for one of the same
# radius 0.5 m along the curb, the paper's pathological case: close enough to be taken for the old
# one. One loop each way, on the mapped map with all and with half of its landmarks.
# Run: sws run scenarios/map_changes.yaml --out out/map_changes
name: map_changes
description: ten trees cut down, ten planted and one swapped 0.5 m after mapping, one loop each way
world:
  spec: lehigh_loop
  seeds: [1]
map:
  source: pipeline
  trike_seed: 1
drive:
  route: loop
  directions: [forward, reverse]
  seed: 51
  world_changes:
    removed_trees: 10
    planted_trees: 10
    swapped_trees: 1
    swap_distance_m: 0.5
localization:
  landmark_fractions: [1.0, 0.5]
  seeds: [1, 2]
