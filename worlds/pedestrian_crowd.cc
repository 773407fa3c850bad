#include "worlds/pedestrian_crowd.h"

#include <algorithm>
#include <cmath>

namespace sws::worlds {

PedestrianCrowd::PedestrianCrowd(const World& world) : world_(world), state_(world.pedestrians.size()) {}

double PedestrianCrowd::Clock(size_t k) const {
  const State& s = state_[k];
  return s.clock_s + (s.walk ? time_s_ - decided_s_ : 0.0);
}

double PedestrianCrowd::Offset(size_t k) const {
  const State& s = state_[k];
  return s.offset_m + s.offset_rate_mps * (time_s_ - decided_s_);
}

Eigen::Vector2d PedestrianCrowd::Position(size_t k) const {
  const Pedestrian& p = world_.pedestrians[k];
  if (!p.walking) return p.PositionAt(0.0);
  const double clock = Clock(k), heading = p.HeadingAt(clock);
  return p.PositionAt(clock) + Eigen::Vector2d(-std::sin(heading), std::cos(heading)) * Offset(k);
}

double PedestrianCrowd::Heading(size_t k) const { return world_.pedestrians[k].HeadingAt(Clock(k)); }

void PedestrianCrowd::AdvanceTo(double t_s, const std::function<FootprintDisc(double)>& robot_at) {
  for (;;) {
    const double decision_s = next_decision_ * kDecisionPeriodS;
    if (decision_s > t_s + 1e-9) break;
    const double dt = decision_s - decided_s_;
    for (State& s : state_) {
      if (s.walk) s.clock_s += dt;
      s.offset_m += s.offset_rate_mps * dt;
    }
    decided_s_ = time_s_ = decision_s;
    ++next_decision_;
    const FootprintDisc robot = robot_at(decision_s);
    for (size_t k = 0; k < state_.size(); ++k) Decide(k, robot);
  }
  time_s_ = std::max(time_s_, t_s);
}

void PedestrianCrowd::Decide(size_t k, const FootprintDisc& robot) {
  const Pedestrian& p = world_.pedestrians[k];
  State& s = state_[k];
  if (!p.walking) return;
  const double heading = p.HeadingAt(s.clock_s);
  const Eigen::Vector2d forward(std::cos(heading), std::sin(heading)), left(-forward.y(), forward.x());
  const Eigen::Vector2d rel = robot.center - Position(k);
  const double ahead = rel.dot(forward), lateral = rel.dot(left);
  const double need = p.radius_m + robot.radius_m + kRoomM;  // centre to centre, to pass with room
  const bool near = ahead > -need && ahead < need + kLookAheadM && std::abs(lateral) < need + 0.5;
  double target = 0.0;  // back on its path, unless the robot is near
  s.walk = true;
  if (near) {
    target = s.offset_m;  // alongside with room: hold the line
    if (std::abs(lateral) < need) {
      // In the way: step away from the robot's side; stand while it is ahead.
      target = s.offset_m - (lateral >= 0 ? 1.0 : -1.0) * (need - std::abs(lateral) + 0.05);
      s.walk = ahead < 0.0;
    }
  }
  target = std::clamp(target, -kMaxSidestepM, kMaxSidestepM);
  s.offset_rate_mps = std::clamp((target - s.offset_m) / kDecisionPeriodS, -kSidestepSpeedMps, kSidestepSpeedMps);
}

}  // namespace sws::worlds
