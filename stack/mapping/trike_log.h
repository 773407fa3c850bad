// What the mapping pipeline needs from a trike log besides its streams: the map frame's origin
// and the trike's geometry (wheel radius, track, sensor mounts), read from the log's metadata
// (`map_origin`, `sensor_configs`; docs/log-format.md).
#pragma once

#include <map>
#include <string>

#include "stack/common/map_frame.h"
#include "stack/common/rigid_transform.h"
#include "stack/io/recording.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::mapping {

// Stream names of a trike log (robot/trike.yaml).
struct TrikeStreams {
  std::string wheel_ticks = "wheel_ticks";
  std::string imu = "imu";
  std::string gps = "gps";
  std::string lidar_left = "lidar_left";
  std::string lidar_right = "lidar_right";
  std::string lidar_rear = "lidar_rear";
  std::string ground_truth = "ground_truth";  // optional (simulated logs)
};

struct TrikeGeometry {
  GeoOrigin origin;                       // of the map frame
  double wheel_radius_m = 0.0;            // encoder wheels
  double track_width_m = 0.0;             // between the encoder wheels
  std::map<std::string, Rigid3d> base_from_sensor;  // by stream name
  Eigen::Vector3d base_from_gps_antenna = Eigen::Vector3d::Zero();
  double lidar_range_sigma_m = 0.01;      // from the rear lidar's config
  double lidar_bearing_sigma_rad = 0.0;   // angular resolution / sqrt(12) of the rear lidar

  const Rigid3d& BaseFromSensor(const std::string& stream) const;
};

// Throws InputError naming the log and what is missing (a stream, a metadata key, a field)
// when the log cannot be mapped.
// The encoder step between two wheel-tick messages: distance travelled by the midpoint of the
// encoder wheels (m, along the ground) and heading change (rad, left positive).
struct WheelStep {
  double distance_m = 0.0;
  double turn_rad = 0.0;
};
WheelStep EncoderStep(const msgs::WheelTicks& last, const msgs::WheelTicks& now, const TrikeGeometry& geometry);

TrikeGeometry ReadTrikeGeometry(const io::Recording& log, const TrikeStreams& streams = {});

}  // namespace sws::mapping
