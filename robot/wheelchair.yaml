# An Invacare M91 Pronto-like mid-wheel-drive power chair with the paper's sensors (section 5.1,
# Fig. 9): 4096 CPR encoders on both drive wheels, a 3DM-GX1 gyro, a Hokuyo UTM-30LX nodding
# +-5 deg on a Dynamixel AX-12A, two IFM O3D200 time-of-flight cameras, and a consumer GPS.
name: wheelchair
description: Invacare M91 Pronto-like power chair with the paper's sensor suite
base:
  kinematics: differential
  length_m: 1.05
  width_m: 0.64
  height_m: 0.95
  mass_kg: 190.0             # chair 110 kg + user 80 kg
  wheel_radius_m: 0.17       # 14 inch drive wheels
  track_width_m: 0.56
  caster_radius_m: 0.075     # 6 inch casters, front and rear
  caster_offset_m: 0.38
  caster_load_share: 0.3     # sprung casters: the drive wheels carry 70 % of the weight on level ground
  caster_stiffness_npm: 6000.0
  max_speed_mps: 1.2         # the local planner's upper bound (section 5.5.2)
  max_yaw_rate_radps: 1.0
  max_acceleration_mps2: 0.8
  response_time_s: 0.2       # motion control module
  wheel_torque_limit_nm: 45.0
  tire_friction: 0.9
encoders: {counts_per_revolution: 4096, rate_hz: 50.0}
imus:
  - model: Microstrain 3DM-GX1
    mount: {xyz_m: [0.0, 0.0, 0.35]}
    rate_hz: 100.0
    gyro_sigma_radps: 0.0035
    gyro_bias_sigma_radps: 0.003
    gyro_bias_walk_radps_per_sqrt_s: 0.0003
    reports_orientation: false
lidars:
  - name: lidar_nodding
    model: Hokuyo UTM-30LX
    mount: {xyz_m: [0.30, -0.28, 0.92]}   # on the right arm beside the joystick
    beams: 1081
    fov_rad: 4.712389                     # 270 deg
    rate_hz: 40.0
    range_min_m: 0.1
    range_max_m: 30.0
    range_sigma_m: 0.01
    angle_jitter_rad: 0.0005
    min_albedo: 0.06
    dropout_probability: 0.6
    nodding: true
servo:
  lower_rad: -0.0872665
  upper_rad: 0.0872665
  max_speed_radps: 1.05
  speed_jitter: 0.15
  dwell_s: 0.02
  rate_hz: 40.0
tof_cameras:
  - name: tof_left
    mount: {xyz_m: [0.20, 0.22, 1.25], rpy_rad: [0.0, 0.55, 0.30]}    # pitched down, yawed left
    width: 60
    height: 48
    horizontal_fov_rad: 0.698132          # 40 deg
    vertical_fov_rad: 0.523599            # 30 deg
    rate_hz: 7.0
    range_max_m: 6.0
    range_sigma_m: 0.02
  - name: tof_right
    mount: {xyz_m: [0.20, -0.22, 1.25], rpy_rad: [0.0, 0.55, -0.30]}
    width: 60
    height: 48
    horizontal_fov_rad: 0.698132
    vertical_fov_rad: 0.523599
    rate_hz: 7.0
    range_max_m: 6.0
    range_sigma_m: 0.02
gps:
  - mount: {xyz_m: [0.0, 0.0, 1.3]}
    rate_hz: 1.0
    open_sky_sigma_m: 1.5
    facade_sigma_m: 5.0
    canopy_sigma_m: 4.0
    correlation_time_s: 30.0
    reported_sigma_m: 2.5
