# The paper's generalization test (section 6.1, Fig. 14): a second neighbouring block mapped with
# the same parameters, a loop of about 585 m with about 129 poles, and the new false positives it
# showed: window and door supports on glass fronts and chain-link fence posts.
name: second_block
description: Paper's second block (loop ~585 m, ~129 poles, glass fronts, chain-link fences)
seed: 1
origin: {latitude_deg: 40.6085, longitude_deg: -75.3745, altitude_m: 105.0}
grid:
  blocks_x: 3
  blocks_y: 3
  block_widths_m: [90.0, 120.0, 90.0]
  block_depths_m: [80.0, 178.0, 80.0]
  street_width_m: 12.0
  sidewalk_width_m: 3.0
  ns_street_names: [Vine Street, Webster Street, Adams Street, Polk Street]
  ew_street_names: [Packard Avenue, Morton Street, Fourth Street, Third Street]
terrain:
  row_grades: [-0.03, -0.085, -0.02]
loop:
  first_block: [1, 1]
  last_block: [1, 1]
  offset_from_curb_m: 1.5
poles:
  placement: loop
  tree:          {spacing_m: 8.5, spacing_jitter_m: 2.5, side_fraction: 1.0, inset_m: 0.75, radius_min_m: 0.10, radius_max_m: 0.24, height_min_m: 2.5, height_max_m: 4.0}
  parking_meter: {spacing_m: 6.0, spacing_jitter_m: 0.3, side_fraction: 0.25, inset_m: 0.45, radius_min_m: 0.04, radius_max_m: 0.05, height_min_m: 1.25, height_max_m: 1.45}
  lamp_post:     {spacing_m: 25.0, spacing_jitter_m: 4.0, side_fraction: 1.0, inset_m: 0.5, radius_min_m: 0.08, radius_max_m: 0.12, height_min_m: 4.5, height_max_m: 7.0}
  street_sign:   {spacing_m: 8.0, spacing_jitter_m: 2.0, side_fraction: 1.0, inset_m: 0.4, radius_min_m: 0.025, radius_max_m: 0.035, height_min_m: 2.4, height_max_m: 3.0}
  fire_hydrant:  {spacing_m: 50.0, spacing_jitter_m: 15.0, side_fraction: 0.75, inset_m: 0.5, radius_min_m: 0.12, radius_max_m: 0.16, height_min_m: 0.6, height_max_m: 0.8}
scene:
  glass_front_fraction: 0.35
  fence_fraction: 0.15
  benches: 3
  bikes: 1
  bagged_meters: 0
pedestrians: {standing: 6, walking: 8}
destinations:
  - {name: Corner of Webster and Morton, loop_fraction: 0.0}
  - {name: Lab entrance on Adams Street, loop_fraction: 0.3}
  - {name: Cafe on Fourth Street, loop_fraction: 0.55}
  - {name: Library on Webster Street, loop_fraction: 0.8}
route: {coverage: loop}
