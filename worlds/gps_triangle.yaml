# The paper's Fig. 2 experiment: an 80 m triangular sidewalk loop in a park, partly lined with
# large trees and near building facades, where GPS multipath is worst.
name: gps_triangle
description: Fig. 2 triangle loop (~80 m) lined with large trees
seed: 1
origin: {latitude_deg: 40.6058, longitude_deg: -75.3772, altitude_m: 115.0}
grid:
  blocks_x: 3
  blocks_y: 3
  block_widths_m: [60.0, 70.0, 60.0]
  block_depths_m: [60.0, 60.0, 60.0]
  street_width_m: 10.0
  sidewalk_width_m: 3.0
  park_blocks: [[1, 1]]
loop:
  first_block: [1, 1]
  last_block: [1, 1]
  polygon_m: [[-13.33, -7.70], [13.33, -7.70], [0.0, 15.40]]
  path_width_m: 2.0
poles:
  placement: loop
  tree:          {spacing_m: 5.0, spacing_jitter_m: 1.0, side_fraction: 0.6, inset_m: 1.2, radius_min_m: 0.25, radius_max_m: 0.40, height_min_m: 3.0, height_max_m: 4.5}
  parking_meter: {side_fraction: 0.0}
  lamp_post:     {spacing_m: 15.0, spacing_jitter_m: 2.0, side_fraction: 0.35, inset_m: 0.6, radius_min_m: 0.08, radius_max_m: 0.12, height_min_m: 4.0, height_max_m: 5.0}
  street_sign:   {side_fraction: 0.0}
  fire_hydrant:  {side_fraction: 0.0}
scene:
  building_height_min_m: 10.0
  building_height_max_m: 25.0
  benches: 0
  bikes: 0
pedestrians: {standing: 2, walking: 3}
destinations:
  - {name: South-west corner, loop_fraction: 0.0}
  - {name: South-east corner, loop_fraction: 0.3333}
  - {name: North corner, loop_fraction: 0.6667}
route: {coverage: loop, waypoint_spacing_m: 2.0}
