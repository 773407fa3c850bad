// The simulation backend: a Simulation and its SensorSuite behind the driver interfaces. The
// velocity commands sent to Base() drive the simulated motion control module; AdvanceTo steps the
// physics. Ground truth is available here (and only here) through GroundTruth().
#pragma once

#include <map>
#include <memory>

#include "robot/backends/sim/sim_sink.h"
#include "robot/drivers/queued_source.h"
#include "robot/drivers/robot_backend.h"
#include "sim/sensors/sensor_suite.h"
#include "sim/simulation/simulation.h"

namespace sws::robot {

class SimBackend final : public RobotBackend, private BaseController {
 public:
  SimBackend(const worlds::World& world, const RobotSpec& robot, const Rigid2d& start, uint64_t seed,
             const sim::SimulationConfig& config = {});

  std::string name() const override { return "sim"; }
  Time Now() const override { return sim_.time(); }
  void AdvanceTo(Time until) override;

  std::vector<std::string> LaserChannels() const override;
  std::vector<std::string> DepthChannels() const override;
  LaserScanner* Laser(const std::string& channel) override;
  DepthCamera* Depth(const std::string& channel) override;
  WheelEncoders* Encoders() override { return &sink_.wheel_ticks; }
  InertialUnit* Imu() override { return sink_.imu.get(); }
  GpsReceiver* Gps() override { return sink_.gps.get(); }
  Servo* NoddingServo() override { return sink_.servo.get(); }
  BaseController* Base() override { return this; }
  PoseSource* GroundTruth() { return &sink_.ground_truth; }

  sim::Simulation& simulation() { return sim_; }
  // Every message also goes here when set (the recorder).
  void SetTap(sim::SensorSink* tap) { sink_.tap = tap; }
  // With queueing off the driver interfaces stay empty and only the tap sees messages.
  void SetQueueing(bool on) { sink_.queueing = on; }

 private:
  void Send(const msgs::VelocityCommand& command) override;

  sim::Simulation sim_;
  sim::SensorSuite suite_;
  QueueSink sink_;
};

}  // namespace sws::robot
