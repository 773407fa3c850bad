// The walking pedestrians as they move with a robot among them: each walks its closed path
// (Pedestrian::PositionAt, the free walk) but gives way to the robot as people on a sidewalk do.
// When the robot is in its way it stops, steps aside until it can pass with room, walks on, and
// drifts back onto its path once the robot is behind it. Without this a kinematic pedestrian walks
// through the robot and shoves it.
//
// Decisions are taken every kDecisionPeriodS from the robot's footprint at that instant and hold
// until the next one; between them positions are linear in time. So a replay that knows the robot's
// pose at the decision instants (the 50 Hz ground truth does) reproduces every position exactly.
#pragma once

#include <functional>
#include <vector>

#include "worlds/world.h"

namespace sws::worlds {

// A circle covering the robot's footprint (map frame, m).
struct FootprintDisc {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

class PedestrianCrowd {
 public:
  static constexpr double kDecisionPeriodS = 0.1;
  static constexpr double kRoomM = 0.25;          // free space kept between robot and person
  static constexpr double kLookAheadM = 1.2;      // a person reacts this far (beyond touching) ahead
  static constexpr double kSidestepSpeedMps = 0.6;
  static constexpr double kMaxSidestepM = 2.0;

  // The crowd at time zero: everyone where the free walk puts them.
  explicit PedestrianCrowd(const World& world);

  // Moves time forward to t_s (not backwards), deciding at every decision instant passed;
  // robot_at(t) is the robot's footprint at decision instant t.
  void AdvanceTo(double t_s, const std::function<FootprintDisc(double)>& robot_at);

  double time_s() const { return time_s_; }
  // Where pedestrian k (the world's index) is now, and which way it faces (rad).
  Eigen::Vector2d Position(size_t k) const;
  double Heading(size_t k) const;
  size_t size() const { return state_.size(); }
  // Seconds pedestrian k has stood still so far (0 for one that never gave way).
  double WaitedS(size_t k) const { return time_s_ - Clock(k); }

 private:
  struct State {
    double clock_s = 0.0;   // time walked at the last decision: the free walk's argument
    double offset_m = 0.0;  // to the left of its walking direction, at the last decision
    bool walk = true;       // decided: walking until the next decision
    double offset_rate_mps = 0.0;
  };
  double Clock(size_t k) const;
  double Offset(size_t k) const;
  void Decide(size_t k, const FootprintDisc& robot);

  const World& world_;
  std::vector<State> state_;
  double time_s_ = 0.0;
  double decided_s_ = 0.0;  // the last decision instant
  long next_decision_ = 1;  // index of the next decision instant
};

}  // namespace sws::worlds
