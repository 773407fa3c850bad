# A crowd (paper section 6.2 asks what happens if half the landmarks are occluded by pedestrians):
# the map is made on a quiet day (8 standing and 12 walking people on the loop); the chair drives
# among 40 standing and 120 walking people, who hide poles, look like poles and step out of its
# way. One loop each way on the full mapped map.
# Run: sws run scenarios/crowd_occlusion.yaml --out out/crowd_occlusion
name: crowd_occlusion
description: the chair among 40 standing and 120 walking pedestrians, one loop each way
world:
  spec: lehigh_loop
  seeds: [1]
map:
  source: pipeline
  trike_seed: 1
drive:
  route: loop
  directions: [forward, reverse]
  seed: 61
  world_changes:
    standing_pedestrians: 40
    walking_pedestrians: 120
localization:
  landmark_fractions: [1.0]
  seeds: [1, 2]
