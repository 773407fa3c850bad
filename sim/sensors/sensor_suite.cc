#include "sim/sensors/sensor_suite.h"

#include <fmt/format.h>

namespace sws::sim {
SensorSuite::SensorSuite(const Simulation& sim, uint64_t seed, const SensorSuiteConfig& config)
    : config_(config),
      rays_(sim.model(), sim.data()),
      encoders_(sim.robot().encoders, sim.LeftWheelAngle(), sim.RightWheelAngle()),
      ground_truth_period_(Duration::Seconds(1.0 / config.ground_truth_rate_hz)) {
  const robot::RobotSpec& robot = sim.robot();
  const RandomStream root(seed, "sensors:" + robot.name);
  for (size_t i = 0; i < robot.imus.size(); ++i) {
    imus_.emplace_back(robot::ImuChannel(i), ImuModel(robot.imus[i], robot::ImuChannel(i), root.Derive(robot::ImuChannel(i))));
  }
  bool any_nodding = false;
  if (config.lidars) {
    for (const robot::LidarSpec& l : robot.lidars) {
      lidars_.push_back({LidarModel(l, sim.model(), root.Derive(l.name)), l.name, l.nodding, sim.MapFromSite(l.name)});
      any_nodding = any_nodding || l.nodding;
    }
  }
  if (any_nodding) servo_ = std::make_unique<NoddingServo>(robot.servo, root.Derive("servo"));
  if (config.tof_cameras) {
    for (const robot::TofCameraSpec& c : robot.tof_cameras) tofs_.emplace_back(c.name, TofCameraModel(c, root.Derive(c.name)));
  }
  for (size_t i = 0; i < robot.gps.size(); ++i) {
    gps_.emplace_back(robot::GpsChannel(i), GpsModel(robot.gps[i], sim.world(), root.Derive(robot::GpsChannel(i))));
  }
  for (Lidar& l : lidars_) l.last_pose = LidarPose(sim, l, sim.time());
  last_time_ = sim.time();
}

double SensorSuite::ServoAngleAt(Time t) { return servo_ ? servo_->AngleAt(t) : 0.0; }

Rigid3d SensorSuite::LidarPose(const Simulation& sim, const Lidar& lidar, Time t) {
  const Rigid3d mount = sim.MapFromSite(lidar.site);
  if (!lidar.nodding) return mount;
  // Positive servo angles tilt the scan plane up: a rotation about the sensor's y axis by -angle.
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(-servo_->AngleAt(t), Eigen::Vector3d::UnitY()));
  return mount * Rigid3d(Eigen::Vector3d::Zero(), tilt);
}

void SensorSuite::AfterStep(const Simulation& sim, SensorSink& sink) {
  const Time now = sim.time();
  rays_.Update(*sim.data());
  if (auto m = encoders_.Sample(now, sim.LeftWheelAngle(), sim.RightWheelAngle())) sink.Emit("wheel_ticks", *m);
  const msgs::PoseStamped truth = sim.GroundTruth();
  for (size_t i = 0; i < imus_.size(); ++i) {
    const Rigid3d pose = sim.MapFromSite(imus_[i].first);
    if (auto m = imus_[i].second.Sample(now, pose, truth.angular_velocity_radps, truth.linear_velocity_mps)) {
      sink.Emit(imus_[i].first, *m);
    }
  }
  if (servo_) {
    if (auto m = servo_->Sample(now)) sink.Emit("servo", *m);
  }
  for (Lidar& l : lidars_) {
    const Rigid3d pose = LidarPose(sim, l, now);
    if (auto scan = l.model.Advance(now, l.last_pose, last_time_, pose, rays_)) sink.Emit(l.site, *scan);
    l.last_pose = pose;
  }
  for (auto& [name, tof] : tofs_) {
    if (auto m = tof.Sample(now, sim.MapFromSite(name), rays_)) sink.Emit(name, *m);
  }
  for (auto& [name, gps] : gps_) {
    if (auto m = gps.Sample(now, sim.MapFromSite(name).translation())) sink.Emit(name, *m);
  }
  if (now >= next_ground_truth_) {
    next_ground_truth_ = next_ground_truth_ + ground_truth_period_;
    sink.Emit("ground_truth", truth);
  }
  last_time_ = now;
}

}  // namespace sws::sim
