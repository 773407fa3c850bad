#include "stack/localization/range_bearing_robot.h"

namespace sws::localization {

PoleParticleFilterConfig FilterConfigFor(const RangeBearingRobot& robot, PoleParticleFilterConfig base) {
  base.range_sigma_m = robot.sensor.range_sigma_m;
  base.bearing_sigma_rad = robot.sensor.bearing_sigma_rad;
  base.motion = robot.odometry.noise;
  // Sightings reach past the sensor's range by their noise; those are sightings too.
  base.max_range_m = robot.sensor.max_range_m + 3.0 * robot.sensor.range_sigma_m;
  base.expected_min_range_m = robot.sensor.min_range_m;
  base.expected_range_m = robot.sensor.max_range_m;
  base.field_of_view_rad = robot.sensor.field_of_view_rad;
  return base;
}

PoleParticleFilterConfig RangeBearingFilterDefaults() {
  PoleParticleFilterConfig c;
  c.particles = 500;
  c.proposal = "observations";
  c.resample_kernel_h = 0.5;
  c.align_window_m = 0.0;  // docs/range-bearing.md's figures are without it
  return c;
}

}  // namespace sws::localization
