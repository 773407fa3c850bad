# A city-scale world (35 blocks) to show how generation, loading and sensing scale: poles on
# every sidewalk, a route network over every sidewalk and crosswalk, and a crowd.
name: city
description: City-scale world, 7 x 5 blocks, poles on every sidewalk
seed: 1
origin: {latitude_deg: 40.6100, longitude_deg: -75.3800, altitude_m: 100.0}
grid:
  blocks_x: 7
  blocks_y: 5
  block_width_m: 95.0
  block_depth_m: 80.0
  street_width_m: 12.0
  sidewalk_width_m: 3.0
  park_blocks: [[3, 2]]
terrain:
  row_grades: [0.0, 0.05, 0.085, 0.085, 0.03]
  column_grades: [0.0, 0.0, 0.02, 0.0, 0.0, -0.02, 0.0]
loop:
  first_block: [2, 1]
  last_block: [4, 3]
poles:
  placement: all
pedestrians: {standing: 60, walking: 120}
scene:
  benches: 30
  bikes: 6
  bagged_meters: 10
destinations:
  - {name: City hall, loop_fraction: 0.05}
  - {name: Market, loop_fraction: 0.3}
  - {name: Station, loop_fraction: 0.55}
  - {name: Clinic, loop_fraction: 0.8}
route: {coverage: all}
