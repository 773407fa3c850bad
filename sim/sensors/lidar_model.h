// A 2D scanning lidar by ray casting. Beams are cast at their own times within the sweep (the
// sensor pose interpolated between physics steps), so motion during a scan distorts it as on a
// real scanner. Per beam: range noise, angular jitter, a no-return outside the range limits,
// and dropouts on low-albedo surfaces (the paper's dark lamp posts); intensity falls with range.
// Sees ground, landmarks, structure, pedestrians and tree crowns; not markings or the robot.
#pragma once

#include <optional>
#include <vector>

#include "robot/robot_spec.h"
#include "sim/raycast/ray_caster.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"
#include "stack/msgs/laser_scan.h"

namespace sws::sim {

// Lidar albedo of each geom of a model, from its material (worlds/materials.h); 0.5 when none.
std::vector<float> GeomAlbedos(const mjModel* model);

class LidarModel {
 public:
  LidarModel(const robot::LidarSpec& spec, const mjModel* model, RandomStream random);

  // Casts the beams due by `now`, given the sensor's pose at the previous step and now, and
  // returns a scan once its last beam is cast. Call every physics step.
  std::optional<msgs::LaserScan> Advance(Time now, const Rigid3d& map_from_sensor_before, Time before,
                                         const Rigid3d& map_from_sensor_now, const RayCaster& rays);

  const msgs::LaserScan& partial() const { return scan_; }
  Duration period() const { return period_; }

 private:
  void StartScan(Time start);

  robot::LidarSpec spec_;
  std::vector<float> albedo_;
  RandomStream random_;
  Duration period_;
  Duration beam_dt_;
  msgs::LaserScan scan_;
  size_t next_beam_ = 0;
  int64_t scan_index_ = 0;
};

}  // namespace sws::sim
