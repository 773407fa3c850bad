# A stand-in for the paper's test area in South Bethlehem, PA (section 6, Fig. 13): a sidewalk
# loop of about 944 m around a 3 x 2 block area, north-south streets climbing about 8.5 % over
# about 175 m, six street crossings with stop conditions, ten named destinations, and the
# construction on Vine Street that closed the link between destinations 1 and 10 (Table 1).
name: lehigh_loop
description: Paper test area stand-in (loop ~944 m, ~187 poles, 8.5 % grades, 6 crossings)
seed: 1
origin: {latitude_deg: 40.6070, longitude_deg: -75.3780, altitude_m: 110.0}

grid:
  blocks_x: 5
  blocks_y: 4
  block_width_m: 92.0
  block_depth_m: 83.0
  street_width_m: 12.0
  sidewalk_width_m: 3.0
  curb_height_m: 0.15
  ns_street_names: [New Street, Vine Street, Adams Street, Brodhead Avenue, Webster Street, Polk Street]
  ew_street_names: [Montclair Avenue, Packard Avenue, Summit Street, Morton Street, Fourth Street]

terrain:
  base_elevation_m: 0.0
  # Block rows south to north; the loop's rows (1 and 2) fall 8.5 % towards the river.
  row_grades: [-0.04, -0.085, -0.085, -0.03]

loop:
  first_block: [1, 1]
  last_block: [3, 2]
  offset_from_curb_m: 1.5

poles:
  placement: loop
  tree:          {spacing_m: 8.0, spacing_jitter_m: 2.0, side_fraction: 0.9, inset_m: 0.75, radius_min_m: 0.10, radius_max_m: 0.24, height_min_m: 2.5, height_max_m: 4.0}
  parking_meter: {spacing_m: 6.5, spacing_jitter_m: 0.3, side_fraction: 0.4, inset_m: 0.45, radius_min_m: 0.04, radius_max_m: 0.05, height_min_m: 1.25, height_max_m: 1.45}
  lamp_post:     {spacing_m: 28.0, spacing_jitter_m: 4.0, side_fraction: 1.0, inset_m: 0.5, radius_min_m: 0.08, radius_max_m: 0.12, height_min_m: 4.5, height_max_m: 7.0}
  street_sign:   {spacing_m: 8.0, spacing_jitter_m: 2.0, side_fraction: 0.8, inset_m: 0.4, radius_min_m: 0.025, radius_max_m: 0.035, height_min_m: 2.4, height_max_m: 3.0}
  fire_hydrant:  {spacing_m: 60.0, spacing_jitter_m: 15.0, side_fraction: 0.6, inset_m: 0.5, radius_min_m: 0.12, radius_max_m: 0.16, height_min_m: 0.6, height_max_m: 0.8}

scene:
  glass_front_fraction: 0.12
  fence_fraction: 0.04
  benches: 4
  bikes: 1
  bagged_meters: 0

pedestrians:
  standing: 8
  walking: 12

destinations:
  - {name: Apartment 20 on Morton Street, loop_fraction: 0.78}
  - {name: Police station on Morton Street, loop_fraction: 0.70}
  - {name: Book store at Campus Square, loop_fraction: 0.60}
  - {name: Apartment 14 on Morton Street, loop_fraction: 0.53}
  - {name: Entrance to Whitaker Lab on Webster Street, loop_fraction: 0.42}
  - {name: Entrance to Whitaker Lab on Packard Avenue, loop_fraction: 0.28}
  - {name: Entrance to Mudd on Packard Avenue, loop_fraction: 0.20}
  - {name: Iacocca plaza on Packard Avenue, loop_fraction: 0.13}
  - {name: Entrance to STEPS on Packard Avenue, loop_fraction: 0.05}
  - {name: Entrance to STEPS on Vine Street, loop_fraction: 0.92}

closures:
  - {between: [1, 10], reason: sidewalk construction on Vine Street}

route:
  coverage: loop
  waypoint_spacing_m: 5.0
