// Geometric collision detection between the robot's footprint and the scenery. Scenery geoms are
// kept out of MuJoCo's contact detection (it costs a pair loop over every geom each step, and
// nothing may push a pole over), so contacts with poles, buildings, fences, benches, bikes and
// pedestrians are found here, in 2D: the footprint rectangle against circles and boxes.
#pragma once

#include <string>
#include <vector>

#include "robot/footprint.h"
#include "robot/robot_spec.h"
#include "stack/common/rigid_transform.h"
#include "worlds/pedestrian_crowd.h"
#include "worlds/world.h"

namespace sws::sim {

struct CollisionEvent {
  double time_s = 0.0;
  std::string object;  // "pole 12 (lamp_post)", "building 3", "pedestrian 5", "bench", ...
};

class CollisionMonitor {
 public:
  CollisionMonitor(const worlds::World& world, const robot::BaseSpec& base);

  // Checks the footprint at `map_from_base` at time t, with the pedestrians where `pedestrians`
  // has them; records an event for every object newly in contact. Returns the number of objects in
  // contact now.
  int Check(const Rigid3d& map_from_base, double t_s, const worlds::PedestrianCrowd& pedestrians);
  const std::vector<CollisionEvent>& events() const { return events_; }

 private:
  struct Circle {
    Eigen::Vector2d center;
    double radius;
    std::string name;
  };
  bool Touches(const Rigid2d& map_from_base, const Eigen::Vector2d& c, double r) const;
  bool Touches(const Rigid2d& map_from_base, const worlds::AlignedBox2d& box) const;

  const worlds::World& world_;
  robot::Footprint footprint_;
  std::vector<Circle> static_circles_;
  std::vector<std::string> in_contact_;
  std::vector<CollisionEvent> events_;
};

}  // namespace sws::sim
