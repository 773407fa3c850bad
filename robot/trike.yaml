# The Mapping Trike (section 4.1, Fig. 4): a commercial tricycle with a steered front wheel,
# 4096 CPR encoders on the rear wheels, two side-facing SICK LMS291 scanning vertical planes at
# 75 Hz, a rear-facing LMS291 scanning horizontally, and a Microstrain 3DM-GX3-45 with attitude
# and gyro at 100 Hz and GPS at 4 Hz with the receiver's covariance.
name: trike
description: Mapping Trike with three SICK LMS291 and a 3DM-GX3-45
base:
  kinematics: tricycle
  length_m: 1.9
  width_m: 0.85
  height_m: 1.2
  mass_kg: 130.0             # trike 30 kg + sensors 25 kg + rider 75 kg
  wheel_radius_m: 0.33       # rear wheels carry the encoders
  track_width_m: 0.75
  wheelbase_m: 1.15
  front_wheel_radius_m: 0.33
  max_speed_mps: 2.0
  max_yaw_rate_radps: 0.8
  max_acceleration_mps2: 0.5
  max_steer_rad: 0.6
  response_time_s: 0.5       # a person pedalling
  wheel_torque_limit_nm: 60.0
  tire_friction: 0.9
encoders: {counts_per_revolution: 4096, rate_hz: 100.0}
imus:
  - model: Microstrain 3DM-GX3-45
    mount: {xyz_m: [-0.2, 0.0, 0.9]}
    rate_hz: 100.0
    gyro_sigma_radps: 0.002
    gyro_bias_sigma_radps: 0.001
    gyro_bias_walk_radps_per_sqrt_s: 0.0001
    reports_orientation: true
    orientation_sigma_rad: 0.004
lidars:
  - name: lidar_left           # scans the vertical plane to the left
    model: SICK LMS291-S14
    mount: {xyz_m: [-0.35, 0.30, 1.05], rpy_rad: [1.5707963, 0.0, 1.5707963]}
    beams: 181
    fov_rad: 3.1415927
    rate_hz: 75.0
    range_min_m: 0.2
    range_max_m: 40.0
    range_sigma_m: 0.01
    min_albedo: 0.06
    dropout_probability: 0.6
  - name: lidar_right          # scans the vertical plane to the right
    model: SICK LMS291-S14
    mount: {xyz_m: [-0.35, -0.30, 1.05], rpy_rad: [1.5707963, 0.0, -1.5707963]}
    beams: 181
    fov_rad: 3.1415927
    rate_hz: 75.0
    range_min_m: 0.2
    range_max_m: 40.0
    range_sigma_m: 0.01
    min_albedo: 0.06
    dropout_probability: 0.6
  - name: lidar_rear           # scans horizontally behind the trike, at 0.5 deg: neighbouring
    model: SICK LMS291-S05     # returns 7 cm apart at 8 m, inside the 10 cm cluster distance (Sect. 4.3)
    mount: {xyz_m: [-0.45, 0.0, 0.75], rpy_rad: [0.0, 0.0, 3.1415927]}
    beams: 361
    fov_rad: 3.1415927
    rate_hz: 75.0
    range_min_m: 0.2
    range_max_m: 40.0
    range_sigma_m: 0.01
    min_albedo: 0.06
    dropout_probability: 0.6
gps:
  - mount: {xyz_m: [-0.2, 0.0, 1.35]}
    rate_hz: 4.0
    open_sky_sigma_m: 1.2
    facade_sigma_m: 4.0
    canopy_sigma_m: 3.0
    correlation_time_s: 20.0
    reported_sigma_m: 1.5
    reported_multipath_fraction: 0.25
