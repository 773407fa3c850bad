// Ray-cast sensors against geometry with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/model/model_loader.h"
#include "sim/sensors/lidar_model.h"
#include "sim/sensors/nodding_servo.h"
#include "sim/sensors/tof_camera_model.h"

namespace sws::sim {
namespace {

// A ground plane box and one upright cylinder of radius 0.2 m at (5, 1); material decides albedo.
std::string CylinderScene(const std::string& material) {
  return "<mujoco><asset><material name=\"" + material + "\"/><material name=\"asphalt\"/></asset><worldbody>"
         "<geom type=\"box\" size=\"50 50 0.5\" pos=\"0 0 -0.5\" material=\"asphalt\"/>"
         "<geom name=\"pole\" type=\"cylinder\" size=\"0.2 2\" pos=\"5 1 2\" group=\"1\" material=\"" + material + "\"/>"
         "</worldbody></mujoco>";
}

robot::LidarSpec Hokuyo() {
  robot::LidarSpec s;
  s.name = "lidar";
  s.beams = 1081;
  s.fov_rad = 3 * M_PI / 2;
  s.rate_hz = 40;
  s.range_min_m = 0.1;
  s.range_max_m = 30;
  s.range_sigma_m = 0.01;
  return s;
}

// The next full scan from a sensor standing still at `pose`; `clock` carries time across calls.
msgs::LaserScan Scan(LidarModel& lidar, const RayCaster& rays, const Rigid3d& pose, Time& clock) {
  for (int step = 1; step <= 100; ++step) {
    const Time before = clock;
    clock = clock + Duration::Milliseconds(2);
    if (auto s = lidar.Advance(clock, pose, before, pose, rays)) return *s;
  }
  ADD_FAILURE() << "no scan within 0.2 s";
  return {};
}

}  // namespace

TEST(LidarModel, ScanOfOneCylinderMatchesTheGeometry) {
  LoadedModel m = LoadModelFromString(CylinderScene("painted_metal"));
  DataPtr d(mj_makeData(m.model.get()));
  mj_forward(m.model.get(), d.get());
  const RayCaster rays(m.model.get(), d.get());
  robot::LidarSpec spec = Hokuyo();
  LidarModel lidar(spec, m.model.get(), RandomStream(1, "lidar"));
  const Rigid3d pose = Rigid3d::FromTranslation({0, 0, 0.8});  // level scan at 0.8 m
  Time clock;
  const msgs::LaserScan scan = Scan(lidar, rays, pose, clock);
  ASSERT_EQ(scan.size(), 1081u);
  EXPECT_NEAR(scan.time_increment.seconds(), 0.025 * 0.75 / 1080, 1e-9);
  const Eigen::Vector2d c(5, 1);
  const double r = 0.2;
  int expected_hits = 0, hits = 0;
  for (size_t i = 0; i < scan.size(); ++i) {
    const double a = scan.BeamAngle(i);
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    // Ray-circle intersection: nearest root of |t u - c| = r.
    const double b = u.dot(c), disc = b * b - (c.squaredNorm() - r * r);
    if (disc > 1e-6 && b > 0) {
      ++expected_hits;
      const double t = b - std::sqrt(disc);
      ASSERT_TRUE(scan.IsReturn(i)) << "beam " << i;
      EXPECT_NEAR(scan.ranges_m[i], t, 5 * spec.range_sigma_m) << "beam " << i;
      ++hits;
    } else if (disc < -1e-6) {
      EXPECT_FALSE(scan.IsReturn(i)) << "beam " << i << " hits nothing at 0.8 m over a flat ground";
    }
  }
  // The cylinder spans 2 asin(0.2 / 5.1) = 4.5 deg: about 18 beams at 0.25 deg.
  EXPECT_GE(expected_hits, 17);
  EXPECT_LE(expected_hits, 19);
  EXPECT_EQ(hits, expected_hits);
}

TEST(LidarModel, LowAlbedoSurfacesDropReturns) {
  LoadedModel m = LoadModelFromString(CylinderScene("dark_metal"));
  DataPtr d(mj_makeData(m.model.get()));
  mj_forward(m.model.get(), d.get());
  const RayCaster rays(m.model.get(), d.get());
  robot::LidarSpec spec = Hokuyo();
  spec.min_albedo = 0.06;
  spec.dropout_probability = 0.6;
  LidarModel lidar(spec, m.model.get(), RandomStream(2, "lidar"));
  int returns = 0, beams = 0;
  Time clock;
  for (int k = 0; k < 50; ++k) {
    const msgs::LaserScan scan = Scan(lidar, rays, Rigid3d::FromTranslation({0, 0, 0.8}), clock);
    for (size_t i = 0; i < scan.size(); ++i) {
      const double a = scan.BeamAngle(i);
      if (std::abs(a - std::atan2(1.0, 5.0)) < 0.02) {
        ++beams;
        returns += scan.IsReturn(i);
      }
    }
  }
  // Dark metal (albedo 0.04) keeps 40 % of its returns: 4 sigma of a binomial over the beams.
  ASSERT_GT(beams, 300);
  const double kept = static_cast<double>(returns) / beams;
  EXPECT_NEAR(kept, 0.4, 4 * std::sqrt(0.24 / beams));
}

TEST(NoddingServo, SweepStatisticsMatchThePapersFigure10) {
  robot::ServoSpec spec;  // the wheelchair's defaults
  NoddingServo servo(spec, RandomStream(3, "servo"));
  for (double t = 0; t <= 120.0; t += 0.001) servo.AngleAt(Time::FromSeconds(t));
  const auto& ends = servo.sweep_ends();
  ASSERT_GT(ends.size(), 100u);
  // 40 Hz scans: count the scan start times inside each sweep.
  double total_scans = 0;
  for (size_t k = 1; k < ends.size(); ++k) {
    const double a = ends[k - 1].seconds(), b = ends[k].seconds();
    total_scans += std::floor(b * 40.0) - std::floor(a * 40.0);
  }
  const double sweeps = static_cast<double>(ends.size() - 1);
  const double mean_scans = total_scans / sweeps;
  const double rate_hz = sweeps / (ends.back() - ends.front()).seconds();
  EXPECT_GE(mean_scans, 6.5);  // paper: about 7.5 scans per sweep
  EXPECT_LE(mean_scans, 8.5);
  EXPECT_GE(rate_hz, 4.5);  // paper: 5.35 sweeps per second
  EXPECT_LE(rate_hz, 6.5);
  // The angle stays within the set points.
  for (double t = 0; t < 5; t += 0.01) {
    const double a = servo.AngleAt(Time::FromSeconds(120 + t));
    EXPECT_GE(a, spec.lower_rad - 1e-12);
    EXPECT_LE(a, spec.upper_rad + 1e-12);
  }
}

TEST(TofCameraModel, SeesTheGroundAtTheGeometricRange) {
  LoadedModel m = LoadModelFromString(CylinderScene("painted_metal"));
  DataPtr d(mj_makeData(m.model.get()));
  mj_forward(m.model.get(), d.get());
  const RayCaster rays(m.model.get(), d.get());
  robot::TofCameraSpec spec;
  spec.name = "tof";
  spec.range_sigma_m = 0.0;
  TofCameraModel cam(spec, RandomStream(4, "tof"));
  // 1.25 m up, pitched 0.55 rad down, looking along -x (away from the pole).
  const Rigid3d pose = Rigid3d::FromRollPitchYaw({0, 0, 1.25}, 0, 0.55, M_PI);
  const auto img = cam.Sample(Time(), pose, rays);
  ASSERT_TRUE(img);
  ASSERT_EQ(img->width * img->height, 2880);
  // Every pixel's ray meets the ground z = 0 at 1.25 / (-dz); beyond 6 m it is no return.
  const double tx = std::tan(spec.horizontal_fov_rad / 2), ty = std::tan(spec.vertical_fov_rad / 2);
  int checked = 0;
  for (int r = 0; r < img->height; ++r) {
    for (int c = 0; c < img->width; ++c) {
      const Eigen::Vector3d dir = pose.rotation() * Eigen::Vector3d(1, (1 - 2.0 * (c + 0.5) / img->width) * tx,
                                                                    (1 - 2.0 * (r + 0.5) / img->height) * ty).normalized();
      const double expected = dir.z() < 0 ? 1.25 / -dir.z() : INFINITY;
      if (expected <= spec.range_max_m) {
        EXPECT_NEAR(img->At(r, c), expected, 1e-6);
        ++checked;
      } else {
        EXPECT_FALSE(std::isfinite(img->At(r, c)));
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace sws::sim
