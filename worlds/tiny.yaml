# The smallest useful world, for fast tests: two blocks, one street crossing each way, a few
# poles of every type, a couple of pedestrians.
name: tiny
description: Two-block world for fast tests
seed: 1
origin: {latitude_deg: 40.6070, longitude_deg: -75.3780, altitude_m: 110.0}
grid:
  blocks_x: 2
  blocks_y: 1
  block_width_m: 40.0
  block_depth_m: 30.0
  street_width_m: 10.0
  sidewalk_width_m: 2.5
  margin_m: 5.0
terrain:
  row_grades: [0.05]
loop:
  first_block: [0, 0]
  last_block: [1, 0]
  offset_from_curb_m: 1.25
poles:
  tree:          {spacing_m: 8.0, side_fraction: 1.0, inset_m: 0.6, radius_min_m: 0.10, radius_max_m: 0.2, height_min_m: 2.5, height_max_m: 3.5}
  parking_meter: {spacing_m: 6.0, spacing_jitter_m: 0.2, side_fraction: 0.5, inset_m: 0.4, radius_min_m: 0.04, radius_max_m: 0.05, height_min_m: 1.25, height_max_m: 1.45}
  lamp_post:     {spacing_m: 20.0, side_fraction: 1.0, inset_m: 0.45, radius_min_m: 0.08, radius_max_m: 0.12, height_min_m: 4.5, height_max_m: 6.0}
  street_sign:   {spacing_m: 4.0, side_fraction: 1.0, inset_m: 0.35, radius_min_m: 0.025, radius_max_m: 0.035, height_min_m: 2.4, height_max_m: 3.0}
  fire_hydrant:  {spacing_m: 30.0, side_fraction: 1.0, inset_m: 0.45, radius_min_m: 0.12, radius_max_m: 0.16, height_min_m: 0.6, height_max_m: 0.8}
scene:
  glass_front_fraction: 0.3
  fence_fraction: 0.2
  benches: 1
  bikes: 1
  bagged_meters: 1
pedestrians: {standing: 2, walking: 2}
destinations:
  - {name: West corner, loop_fraction: 0.0}
  - {name: South crossing, loop_fraction: 0.3}
  - {name: North side, loop_fraction: 0.7}
route: {coverage: loop, waypoint_spacing_m: 5.0}
