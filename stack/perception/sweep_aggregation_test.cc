#include "stack/perception/sweep_aggregation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sws::perception {
namespace {

// The chair drives along x at 1 m/s, turning at 0.3 rad/s, past an upright pole of radius 0.1 m;
// 1.0 m tall (below the nod's upper reach); the lidar at (0.3, -0.28, 0.92) nods +-5 deg at 1.05 rad/s (a triangle wave). Scans: 40 Hz,
// 1081 beams over 270 deg, each beam cast at its own time from the pose and tilt of that time.
struct Scene {
  Eigen::Vector2d pole{4.0, -2.0};
  double radius = 0.1;
  Rigid3d base_from_lidar = Rigid3d::FromTranslation({0.3, -0.28, 0.92});
  static Rigid3d Odometry(Time t) {
    const double s = t.seconds(), w = 0.3;
    return Rigid3d::FromRollPitchYaw({std::sin(w * s) / w, (1 - std::cos(w * s)) / w, 0.0}, 0, 0, w * s);
  }
  static double Tilt(Time t) {
    const double period = 2 * 0.17453 / 1.05;  // up and down
    const double phase = std::fmod(t.seconds(), period) / period;
    return phase < 0.5 ? -0.08727 + 0.17453 * 2 * phase : 0.08727 - 0.17453 * 2 * (phase - 0.5);
  }
  // Range along the beam to the pole's surface (z from 0 to its 1.0 m top), or +inf.
  float Cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    const Eigen::Vector2d oc = o.head<2>() - pole, dd = d.head<2>();
    const double a = dd.squaredNorm(), b = 2 * oc.dot(dd), c = oc.squaredNorm() - radius * radius;
    const double disc = b * b - 4 * a * c;
    if (a < 1e-12 || disc < 0) return msgs::LaserScan::kNoReturn;
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    const double z = o.z() + t * d.z();
    return t > 0.1 && t < 30 && z > 0 && z < 1.0 ? static_cast<float>(t) : msgs::LaserScan::kNoReturn;
  }
  msgs::LaserScan Scan(Time start) const {
    msgs::LaserScan s;
    s.stamp = start;
    s.angle_min_rad = -2.356194;
    s.angle_increment_rad = 4.712389 / 1080;
    s.time_increment = Duration::Seconds(1.0 / 40 / 1440);  // 1440 steps per turn, 1081 of them lit
    s.range_min_m = 0.1;
    s.range_max_m = 30;
    for (int i = 0; i < 1081; ++i) {
      const Time t = s.BeamTime(i);
      const Rigid3d map_from_lidar =
          Odometry(t) * base_from_lidar * Rigid3d(Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(-Tilt(t), Eigen::Vector3d::UnitY())));
      const double a = s.BeamAngle(i);
      const Eigen::Vector3d d = map_from_lidar.rotation() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
      s.ranges_m.push_back(Cast(map_from_lidar.translation(), d));
    }
    return s;
  }
};

TEST(SweepAggregation, UndoesTheChairsMotionAndSplitsAtTheServosReversals) {
  const Scene scene;
  SweepAggregator aggregator(scene.base_from_lidar, &Scene::Odometry);
  std::vector<msgs::PointCloud> sweeps;
  int scans = 0;
  for (double t = 0.0; t < 2.0; t += 0.025) {
    // Servo readings at 40 Hz, a little ahead of the scans as on the chair's bus.
    for (double u = t; u < t + 0.025; u += 0.025) aggregator.AddServo({Time::FromSeconds(u + 0.03), Scene::Tilt(Time::FromSeconds(u + 0.03))});
    for (msgs::PointCloud& c : aggregator.AddScan(scene.Scan(Time::FromSeconds(t)))) sweeps.push_back(std::move(c));
    ++scans;
  }
  // A sweep is 0.166 s of nodding: 6-7 scans; 2 s give 11-12 sweeps.
  ASSERT_GE(sweeps.size(), 10u);
  double worst = 0.0;
  size_t points = 0;
  for (const msgs::PointCloud& c : sweeps) {
    EXPECT_GE(c.scan_count, 5);
    EXPECT_LE(c.scan_count, 8);
    // The pole in the base frame at the sweep's end.
    const Eigen::Vector3d pole = Scene::Odometry(c.stamp).inverse() * Eigen::Vector3d(scene.pole.x(), scene.pole.y(), 0);
    for (const Eigen::Vector3f& p : c.points_m) {
      worst = std::max(worst, std::abs((p.cast<double>().head<2>() - pole.head<2>()).norm() - scene.radius));
      ++points;
    }
  }
  EXPECT_GT(points, 500u);
  // Registered, every point lies on the pole's surface; taken at the sweep's end pose the chair's
  // 0.17 m of travel in a sweep would smear them by that much.
  EXPECT_LT(worst, 0.005);
  // The tilt is applied the right way up: each sweep that reaches above the pole's top shows the
  // top at 1.0 m (the wrong sign would mirror the returns about the lidar's 0.92 m).
  int with_top = 0;
  for (const msgs::PointCloud& c : sweeps) {
    float hi = -1e9f;
    for (const Eigen::Vector3f& p : c.points_m) hi = std::max(hi, p.z());
    if (c.points_m.empty()) continue;
    EXPECT_LT(hi, 1.0f + 0.005f) << "sweep at " << c.stamp.seconds();
    with_top += hi > 0.97f;
  }
  EXPECT_GE(with_top, 8);
}

}  // namespace
}  // namespace sws::perception
