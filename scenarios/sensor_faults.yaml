# Sensor faults on one loop (section 5.1's sensors failing on the way): the nodding lidar dark
# for 30 s on the south side, a gyro bias step of 0.01 rad/s (3x the 3DM-GX1's run-to-run bias)
# for 60 s along the east side, and the left encoder stuck for 5 s on the north side; the mapped
# map with all and with half of its landmarks. The faults act on the recorded streams as the
# localization reads them (scenarios/sensor_faults.h), so `sws localize --config` can replay
# the same drive without them.
# Run: sws run scenarios/sensor_faults.yaml --out out/sensor_faults
name: sensor_faults
description: a lidar blackout, a gyro bias step and a stuck encoder on one loop
world:
  spec: lehigh_loop
  seeds: [1]
map:
  source: pipeline
  trike_seed: 1
drive:
  route: loop
  directions: [forward]
  seed: 71
localization:
  landmark_fractions: [1.0, 0.5]
  seeds: [1, 2]
  config:
    faults:
      - {kind: lidar_blackout, from_s: 120, to_s: 150}
      - {kind: gyro_bias, from_s: 330, to_s: 390, value_radps: 0.01}
      - {kind: encoder_stuck, from_s: 600, to_s: 605}
