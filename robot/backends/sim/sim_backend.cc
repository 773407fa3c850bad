#include "robot/backends/sim/sim_backend.h"

namespace sws::robot {

SimBackend::SimBackend(const worlds::World& world, const RobotSpec& robot, const Rigid2d& start, uint64_t seed,
                       const sim::SimulationConfig& config)
    : sim_(world, robot, start, config), suite_(sim_, seed), sink_(robot) {}

void SimBackend::AdvanceTo(Time until) {
  while (sim_.time() < until) {
    sim_.Step();
    suite_.AfterStep(sim_, sink_);
  }
}

void SimBackend::Send(const msgs::VelocityCommand& command) {
  msgs::VelocityCommand stamped = command;
  stamped.stamp = sim_.time();
  sim_.SetCommand(stamped);
  sink_.Emit("cmd_vel", stamped);
}

std::vector<std::string> SimBackend::LaserChannels() const {
  std::vector<std::string> out;
  for (const auto& [name, q] : sink_.lasers) out.push_back(name);
  return out;
}

std::vector<std::string> SimBackend::DepthChannels() const {
  std::vector<std::string> out;
  for (const auto& [name, q] : sink_.depth) out.push_back(name);
  return out;
}

LaserScanner* SimBackend::Laser(const std::string& channel) {
  auto it = sink_.lasers.find(channel);
  return it == sink_.lasers.end() ? nullptr : &it->second;
}

DepthCamera* SimBackend::Depth(const std::string& channel) {
  auto it = sink_.depth.find(channel);
  return it == sink_.depth.end() ? nullptr : &it->second;
}

}  // namespace sws::robot
