#include "stack/perception/sweep_aggregation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sws::perception {

SweepAggregator::SweepAggregator(const Rigid3d& base_from_lidar, std::function<Rigid3d(Time)> odometry,
                                 const SweepAggregationConfig& config)
    : base_from_lidar_(base_from_lidar), odometry_(std::move(odometry)), config_(config) {}

void SweepAggregator::AddServo(const msgs::ServoAngle& angle) {
  servo_.push_back(angle);
  // Keep the readings a scan not yet registered may need: from the last one before it.
  const Time needed = waiting_.empty() ? last_beam_ : std::min(waiting_.front().stamp, last_beam_);
  while (servo_.size() > 2 && servo_[1].stamp <= needed) servo_.pop_front();
}

std::optional<double> SweepAggregator::TiltAt(Time t) const {
  if (servo_.empty() || t > servo_.back().stamp || t < servo_.front().stamp) return std::nullopt;
  const auto it = std::lower_bound(servo_.begin(), servo_.end(), t,
                                   [](const msgs::ServoAngle& a, Time x) { return a.stamp < x; });
  if (it == servo_.begin()) return it->angle_rad;
  const msgs::ServoAngle& b = *it;
  const msgs::ServoAngle& a = *(it - 1);
  const double span = (b.stamp - a.stamp).seconds();
  const double f = span > 0 ? (t - a.stamp).seconds() / span : 1.0;
  return a.angle_rad + f * (b.angle_rad - a.angle_rad);
}

std::vector<msgs::PointCloud> SweepAggregator::AddScan(const msgs::LaserScan& scan) {
  waiting_.push_back(scan);
  return Drain();
}

msgs::PointCloud SweepAggregator::Finish() {
  msgs::PointCloud cloud;
  cloud.stamp = last_beam_;
  cloud.frame_id = "base_link";
  cloud.scan_count = scans_;
  const Rigid3d base_from_odom = odometry_(last_beam_).inverse();
  cloud.points_m.reserve(points_odom_.size());
  for (const Eigen::Vector3d& p : points_odom_) cloud.points_m.push_back((base_from_odom * p).cast<float>());
  points_odom_.clear();
  scans_ = 0;
  return cloud;
}

std::vector<msgs::PointCloud> SweepAggregator::Drain() {
  std::vector<msgs::PointCloud> done;
  while (!waiting_.empty()) {
    const msgs::LaserScan& scan = waiting_.front();
    const size_t n = scan.size();
    if (n == 0) {
      waiting_.pop_front();
      continue;
    }
    const Time first = scan.BeamTime(0), last = scan.BeamTime(n - 1);
    const std::optional<double> tilt_first = TiltAt(first), tilt_last = TiltAt(last);
    if (!tilt_last) {
      if (servo_.empty() || last > servo_.back().stamp) break;  // wait for the servo
      waiting_.pop_front();  // ended before the first reading
      continue;
    }
    if (!tilt_first) {  // began before the first reading
      waiting_.pop_front();
      continue;
    }
    // A reversal of the servo ends the sweep before this scan.
    const double mid = 0.5 * (*tilt_first + *tilt_last);
    if (direction_ == 0) {
      if (std::abs(mid - extreme_) > config_.reversal_rad && scans_ > 0) direction_ = mid > extreme_ ? 1 : -1;
      if (scans_ == 0) extreme_ = mid;
    }
    if (direction_ != 0) {
      if ((mid - extreme_) * direction_ > 0) {
        extreme_ = mid;
      } else if (std::abs(mid - extreme_) > config_.reversal_rad) {
        if (scans_ >= config_.min_scans) {
          done.push_back(Finish());
        } else {
          points_odom_.clear();
          scans_ = 0;
        }
        direction_ = -direction_;
        extreme_ = mid;
      }
    }
    // Register every return: the odometry between the first and last beam, the tilt per beam.
    const Rigid3d odom_first = odometry_(first), odom_last = odometry_(last);
    for (size_t i = 0; i < n; ++i) {
      const float r = scan.ranges_m[i];
      if (!std::isfinite(r) || r < scan.range_min_m || r > config_.max_range_m) continue;
      const Time t = scan.BeamTime(i);
      const double f = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
      const double tilt = TiltAt(t).value_or(*tilt_first + f * (*tilt_last - *tilt_first));
      const double a = scan.BeamAngle(i);
      const Eigen::Vector3d in_lidar =
          Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
      const Rigid3d odom_from_base = Interpolate(odom_first, odom_last, f);
      points_odom_.push_back(odom_from_base * (base_from_lidar_ * in_lidar));
    }
    ++scans_;
    last_beam_ = last;
    waiting_.pop_front();
  }
  return done;
}

}  // namespace sws::perception
