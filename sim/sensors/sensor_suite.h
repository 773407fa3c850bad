// Every sensor a robot carries, simulated: built from its RobotSpec, sampled after each physics
// step at the devices' own rates, and emitted to a SensorSink under the channel names the
// hardware drivers use too. Also the ground-truth pose stream (50 Hz) for evaluation.
//
// Channels: "wheel_ticks"; "imu" (first IMU; "imu1", ... for more); each lidar by its name; the
// nodding servo "servo"; each ToF camera by its name; "gps" (first receiver); "ground_truth".
#pragma once

#include <memory>
#include <vector>

#include "sim/raycast/ray_caster.h"
#include "sim/sensors/gps_model.h"
#include "sim/sensors/imu_model.h"
#include "sim/sensors/lidar_model.h"
#include "sim/sensors/nodding_servo.h"
#include "sim/sensors/sensor_sink.h"
#include "sim/sensors/tof_camera_model.h"
#include "sim/sensors/wheel_encoders.h"
#include "sim/simulation/simulation.h"

namespace sws::sim {

struct SensorSuiteConfig {
  double ground_truth_rate_hz = 50.0;
  bool lidars = true;
  bool tof_cameras = true;
};

class SensorSuite {
 public:
  // Random streams derive from `seed`; the simulation must outlive the suite.
  SensorSuite(const Simulation& sim, uint64_t seed, const SensorSuiteConfig& config = {});

  // Samples every sensor that is due at the simulation's current time (call after each Step).
  void AfterStep(const Simulation& sim, SensorSink& sink);

  const RayCaster& rays() const { return rays_; }
  // Angle of the nodding servo at time t (0 when the robot has none).
  double ServoAngleAt(Time t);

 private:
  struct Lidar {
    LidarModel model;
    std::string site;
    bool nodding;
    Rigid3d last_pose;
  };
  Rigid3d LidarPose(const Simulation& sim, const Lidar& lidar, Time t);

  SensorSuiteConfig config_;
  RayCaster rays_;
  WheelEncoders encoders_;
  std::vector<std::pair<std::string, ImuModel>> imus_;
  std::vector<Lidar> lidars_;
  std::unique_ptr<NoddingServo> servo_;
  std::vector<std::pair<std::string, TofCameraModel>> tofs_;
  std::vector<std::pair<std::string, GpsModel>> gps_;
  Duration ground_truth_period_;
  Time next_ground_truth_;
  Time last_time_;
};

}  // namespace sws::sim
