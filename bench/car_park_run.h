// What the Car Park benchmarks share (../shared/datasets/acfr_car_park/SOURCE.md): the Ute's
// bicycle odometry and laser mount, the start (the laser at the first GPS fix, the heading from
// the first 2 m of GPS motion corrected by the dead-reckoned motion of the laser over the same
// interval, which holds the slip angle at the laser), stepping the odometry to a time, and a
// track's laser positions against the RTK-grade GPS.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "stack/common/error.h"
#include "stack/common/rigid_transform.h"
#include "stack/io/import/acfr_car_park.h"
#include "stack/localization/bicycle_model.h"

namespace sws::bench {

struct CarParkVehicle {
  localization::BicycleModel bicycle;
  Rigid2d base_from_laser;
};

inline CarParkVehicle UteVehicle() {
  const io::import::UteGeometry ute;
  localization::BicycleModelConfig c;
  c.wheelbase_m = ute.wheelbase_m;
  c.encoder_offset_m = ute.encoder_offset_m;
  return {localization::BicycleModel(c), Rigid2d(ute.laser_a_m, ute.laser_b_m, 0.0)};
}

// Steps the odometry (40 Hz speed and steering) forward in time, one increment per sample
// interval (or part of one) up to each requested time.
class CarParkOdometry {
 public:
  CarParkOdometry(const io::import::CarParkData& data, const CarParkVehicle& vehicle, Time start)
      : odometry_(data.odometry), vehicle_(vehicle), now_(start) {
    while (k_ + 1 < odometry_.size() && odometry_[k_ + 1].stamp <= start) ++k_;
  }
  // Calls step(increment, its end time) for each piece of [now, to].
  void AdvanceTo(Time to, const std::function<void(const localization::BicycleIncrement&, Time)>& step) {
    while (now_ < to && k_ < odometry_.size()) {
      const Time next = k_ + 1 < odometry_.size() ? odometry_[k_ + 1].stamp : to;
      const Time end = std::min(next, to);
      if (end > now_) step(vehicle_.bicycle.Increment(odometry_[k_].speed_mps, odometry_[k_].steering_rad, end - now_), end);
      now_ = end;
      if (end == next) ++k_;
    }
  }

 private:
  const std::vector<msgs::SpeedSteering>& odometry_;
  const CarParkVehicle& vehicle_;
  size_t k_ = 0;
  Time now_;
};

// map_from_base at the first GPS fix.
inline Rigid2d CarParkStartPose(const io::import::CarParkData& data, const CarParkVehicle& vehicle) {
  const io::import::LocalFix& start = data.gps.front();
  size_t j = 1;
  while (j < data.gps.size() && (data.gps[j].east_north_m - start.east_north_m).norm() < 2.0) ++j;
  SWS_CHECK(j < data.gps.size(), "the GPS never moves 2 m");
  Rigid2d motion;  // of the base over the same interval, dead reckoned
  CarParkOdometry odometry(data, vehicle, start.stamp);
  odometry.AdvanceTo(data.gps[j].stamp, [&](const localization::BicycleIncrement& inc, Time) { motion = motion * inc.previous_from_current; });
  const Eigen::Vector2d laser_motion = (motion * vehicle.base_from_laser).translation() - vehicle.base_from_laser.translation();
  const Eigen::Vector2d gps_motion = data.gps[j].east_north_m - start.east_north_m;
  const double heading = std::atan2(gps_motion.y(), gps_motion.x()) - std::atan2(laser_motion.y(), laser_motion.x());
  return Rigid2d(start.east_north_m, heading) * Rigid2d(-vehicle.base_from_laser.translation(), 0.0);
}

// At every GPS fix inside the track: the distance from the track's laser position (the antenna
// sits on the laser) to the fix, without alignment.
inline std::vector<double> LaserErrorsAgainstGps(const std::vector<std::pair<Time, Rigid2d>>& track,
                                                 const std::vector<io::import::LocalFix>& gps, const Rigid2d& base_from_laser) {
  std::vector<double> errors;
  for (const io::import::LocalFix& fix : gps) {
    const auto it = std::lower_bound(track.begin(), track.end(), fix.stamp, [](const auto& s, Time t) { return s.first < t; });
    if (it == track.end() || it == track.begin()) continue;
    errors.push_back((it->second * base_from_laser.translation() - fix.east_north_m).norm());
  }
  return errors;
}

}  // namespace sws::bench
