#include "sim/simulation/simulation.h"

#include <fmt/format.h>

#include <cmath>

#include "robot/footprint.h"
#include "sim/vehicle/robot_mjcf.h"
#include "stack/common/error.h"
#include "worlds/mjcf_writer.h"

namespace sws::sim {
namespace {

int JointQpos(const mjModel* m, const char* name) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name);
  SWS_CHECK(j >= 0, std::string("joint missing: ") + name);
  return m->jnt_qposadr[j];
}

}  // namespace

Simulation::Simulation(const worlds::World& world, const robot::RobotSpec& robot, const Rigid2d& start,
                       const SimulationConfig& config)
    : world_(world), robot_(robot), crowd_(world) {
  if (!world.bounds.contains(start.translation())) {
    throw InputError(fmt::format("start ({:.1f}, {:.1f}) is outside world '{}'", start.translation().x(),
                                 start.translation().y(), world.spec.name));
  }
  const Eigen::Vector3d ground(start.translation().x(), start.translation().y(), world.SurfaceElevation(start.translation()));
  const Rigid3d map_from_base(ground, Eigen::Quaterniond(Eigen::AngleAxisd(start.rotation(), Eigen::Vector3d::UnitZ())));
  worlds::MjcfAdditions additions = RobotMjcf(robot, map_from_base);
  additions.timestep_s = config.timestep_s;
  LoadedModel loaded = LoadModelFromString(worlds::WorldToMjcf(world, additions), world.spec.name + "+" + robot.name + ".xml");
  SWS_CHECK(loaded.warnings.empty(), "MuJoCo warned while loading the simulation model: " +
                                         (loaded.warnings.empty() ? "" : loaded.warnings.front()));
  model_ = std::move(loaded.model);
  data_.reset(mj_makeData(model_.get()));
  control_ = std::make_unique<MotionControl>(robot.base, model_.get());
  step_ns_ = Duration::Seconds(config.timestep_s).nanoseconds();
  robot_body_ = mj_name2id(model_.get(), mjOBJ_BODY, "robot");
  root_dof_ = model_->jnt_dofadr[mj_name2id(model_.get(), mjOBJ_JOINT, "robot_root")];
  for (int i = 0; i < model_->nsite; ++i) site_ids_.emplace(mj_id2name(model_.get(), mjOBJ_SITE, i), i);
  const bool tricycle = robot.base.kinematics == "tricycle";
  left_qpos_ = JointQpos(model_.get(), tricycle ? "robot_rear_left_wheel" : "robot_left_wheel");
  right_qpos_ = JointQpos(model_.get(), tricycle ? "robot_rear_right_wheel" : "robot_right_wheel");
  // Pedestrians are the world's mocap bodies, in order.
  first_pedestrian_mocap_ = 0;

  // Settle onto the wheels with zero command, then restart the clock and the wheel angles' origin
  // stays as it is (encoders count from wherever the wheels are).
  MovePedestrians();
  mj_forward(model_.get(), data_.get());
  const int settle_steps = static_cast<int>(std::lround(config.settle_s / config.timestep_s));
  for (int i = 0; i < settle_steps; ++i) {
    control_->Apply(config.timestep_s, data_.get());
    mj_step(model_.get(), data_.get());
  }
  data_->time = 0.0;
}

worlds::FootprintDisc FootprintDiscOf(const robot::BaseSpec& base, const Rigid3d& map_from_base) {
  const robot::Footprint footprint = robot::FootprintOf(base);
  const Eigen::Vector3d center = map_from_base * Eigen::Vector3d(footprint.center_x_m, 0, 0);
  return {center.head<2>(), footprint.CircumRadius()};
}

void Simulation::MovePedestrians() {
  // The robot moves less than a centimetre per step, so the footprint now stands for the one at
  // the decision instant (exactly so when the decision period is a multiple of the time step).
  const worlds::FootprintDisc robot = FootprintDiscOf(robot_.base, MapFromBase());
  crowd_.AdvanceTo(time().seconds(), [&](double) { return robot; });
  for (size_t k = 0; k < world_.pedestrians.size(); ++k) {
    if (!world_.pedestrians[k].walking) continue;
    const Eigen::Vector2d xy = crowd_.Position(k);
    const double yaw = crowd_.Heading(k);
    mjtNum* pos = data_->mocap_pos + 3 * (first_pedestrian_mocap_ + k);
    mjtNum* quat = data_->mocap_quat + 4 * (first_pedestrian_mocap_ + k);
    pos[0] = xy.x();
    pos[1] = xy.y();
    pos[2] = world_.SurfaceElevation(xy);
    quat[0] = std::cos(yaw / 2);
    quat[1] = 0;
    quat[2] = 0;
    quat[3] = std::sin(yaw / 2);
  }
}

void Simulation::Step() {
  const double dt = model_->opt.timestep;
  ++step_count_;
  control_->Apply(dt, data_.get());
  mj_step(model_.get(), data_.get());
  MovePedestrians();  // from the pose at the new time, which the ground truth reports
}

Rigid3d Simulation::MapFromBase() const {
  const mjtNum* p = data_->xpos + 3 * robot_body_;
  const mjtNum* q = data_->xquat + 4 * robot_body_;
  // The body origin is the base frame: on the ground (wheels touching) under the measured axle.
  return Rigid3d(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
}

msgs::PoseStamped Simulation::GroundTruth() const {
  msgs::PoseStamped out;
  out.stamp = time();
  out.parent_from_child = MapFromBase();
  // cvel is (angular, linear) at the body's centre of mass subtree frame; use qvel of the free
  // joint instead: linear velocity in the world frame, angular in the body frame.
  const mjtNum* v = data_->qvel + root_dof_;
  out.linear_velocity_mps = {v[0], v[1], v[2]};
  out.angular_velocity_radps = out.parent_from_child.rotation() * Eigen::Vector3d(v[3], v[4], v[5]);
  return out;
}

Rigid3d Simulation::MapFromSite(const std::string& name) const {
  const auto it = site_ids_.find(name);
  SWS_CHECK(it != site_ids_.end(), "unknown site " + name);
  const int s = it->second;
  const mjtNum* p = data_->site_xpos + 3 * s;
  const mjtNum* m = data_->site_xmat + 9 * s;
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return Rigid3d(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Quaterniond(r));
}

}  // namespace sws::sim
