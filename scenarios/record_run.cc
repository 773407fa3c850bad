#include "scenarios/record_run.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "robot/backends/sim/sim_backend.h"
#include "scenarios/log_recorder.h"
#include "sim/simulation/collision_monitor.h"
#include "stack/common/error.h"
#include "stack/common/version.h"
#include "worlds/world_generator.h"

namespace sws::scenarios {

nlohmann::ordered_json RecordResult::ToJson() const {
  return {{"world_seed", world_seed}, {"sim_s", sim_s},        {"wall_s", wall_s}, {"real_time_factor", real_time_factor},
          {"distance_m", distance_m}, {"bytes", bytes},   {"messages", messages}, {"collisions", collisions},
          {"pedestrian_contacts", pedestrian_contacts}};
}

RecordResult RecordRun(const RecordOptions& o, const std::function<void(double, double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const worlds::WorldSpec loaded = o.world_spec ? *o.world_spec : worlds::LoadWorldSpec(o.world_file);
  const worlds::World world = worlds::GenerateWorld(loaded, o.world_seed.value_or(loaded.seed));
  const worlds::WorldSpec& spec = world.spec;
  robot::RobotSpec robot = robot::LoadRobotSpec(robot::RobotSpecPath(o.robot));
  for (const std::string& off : o.sensors_off) {
    const size_t before = robot.lidars.size() + robot.tof_cameras.size();
    std::erase_if(robot.lidars, [&](const robot::LidarSpec& l) { return l.name == off; });
    std::erase_if(robot.tof_cameras, [&](const robot::TofCameraSpec& c) { return c.name == off; });
    if (robot.lidars.size() + robot.tof_cameras.size() == before) {
      std::string names;
      for (const robot::LidarSpec& l : robot.lidars) names += " " + l.name;
      for (const robot::TofCameraSpec& c : robot.tof_cameras) names += " " + c.name;
      throw InputError(fmt::format("sensors off: robot '{}' has no lidar or ToF camera '{}'; it has:{}", robot.name, off, names));
    }
  }
  if (o.laps < 1) throw InputError(fmt::format("--laps: {} is not a positive number of laps", o.laps));

  sim::DrivePath path;
  if (o.route == "loop") {
    path = sim::LoopPath(world, o.laps, o.reverse);
    path.overlap_m = o.overlap_m;
  } else {
    const size_t colon = o.route.find(':');
    if (colon == std::string::npos) throw InputError(fmt::format("--route: '{}' is neither 'loop' nor 'A:B'", o.route));
    path = sim::DestinationPath(world, o.route.substr(0, colon), o.route.substr(colon + 1));
    if (o.reverse) std::reverse(path.points.begin(), path.points.end());
  }

  io::LogMetadata meta;
  meta.world = spec.name;
  meta.robot = robot.name;
  meta.seed = o.seed;
  meta.software_version = kVersion;
  meta.created_by = "sws sim record";
  meta.sensor_configs = SensorConfigs(robot);
  meta.extra = {{"route", o.route},
                {"laps", std::to_string(o.laps)},
                {"overlap_m", fmt::format("{}", o.overlap_m)},
                {"reverse", o.reverse ? "true" : "false"},
                {"world_seed", std::to_string(world.seed)},
                {"world_spec", JsonArchive::ToJson(spec).dump()},
                // The map frame's geographic origin: what turns GPS fixes into map metres.
                {"map_origin", JsonArchive::ToJson(spec.origin).dump()}};
  io::LogWriter log(o.out, meta);
  LogRecorder recorder(log, robot);

  robot::SimBackend backend(world, robot, path.StartPose(), o.seed, o.simulation);
  backend.SetTap(&recorder);
  backend.SetQueueing(false);  // the recorder has every message; nothing reads the drivers
  sim::RouteDriver driver(path, o.driver, RandomStream(o.seed, "route_driver"), &world, sim::DrivenRobotOf(robot.base),
                          &backend.simulation().pedestrians());
  const Duration control_period = Duration::Seconds(1.0 / o.control_rate_hz);
  sim::CollisionMonitor collisions(world, robot.base);
  RecordResult result;
  result.world_seed = world.seed;
  Eigen::Vector3d last = backend.simulation().MapFromBase().translation();
  int64_t ticks = 0;
  // The stall watch: a driver that creeps (its place on the path found a little further on as it
  // wriggles) is as stuck as one standing.
  constexpr double kStallProgressM = 5.0;
  double progress_mark_m = 0.0, progress_at_s = 0.0;
  while (!driver.done()) {
    const double now_s = backend.Now().seconds();
    if (driver.progress_m() >= progress_mark_m + kStallProgressM) progress_mark_m = driver.progress_m(), progress_at_s = now_s;
    const bool over_time = now_s > o.max_sim_s, stalled = now_s - progress_at_s > o.max_stall_s;
    if (over_time || stalled) {
      const std::string why = over_time ? fmt::format("did not finish within {} s of simulated time", o.max_sim_s)
                                        : fmt::format("made less than {} m of progress in {} s (at {:.0f} s)", kStallProgressM, o.max_stall_s, now_s);
      const std::filesystem::path kept = UnfinishedLogPath(o.out);
      const std::string what = fmt::format("{} on route '{}' in {} (world seed {}, run seed {}): the drive {} (stuck at {:.1f} of {:.1f} m, {})",
                                           robot.name, o.route, o.world_file.string(), world.seed, o.seed, why, driver.progress_m(), driver.total_m(),
                                           driver.Describe(backend.simulation().MapFromBase(), backend.Now()));
      log.SetMetadata("unfinished", what);
      log.FinishAs(kept);
      throw InputError(fmt::format("{}; the drive so far is in {}", what, kept.string()));
    }
    const Rigid3d pose = backend.simulation().MapFromBase();
    backend.Base()->Send(driver.Command(pose, backend.Now(), control_period.seconds()));
    backend.AdvanceTo(backend.Now() + control_period);
    const Eigen::Vector3d now = backend.simulation().MapFromBase().translation();
    result.distance_m += (now - last).norm();
    collisions.Check(backend.simulation().MapFromBase(), backend.Now().seconds(), backend.simulation().pedestrians());
    last = now;
    if (progress && ++ticks % 25 == 0) progress(driver.progress_m(), driver.total_m());
  }
  result.sim_s = backend.Now().seconds();
  for (const sim::CollisionEvent& e : collisions.events()) {
    const bool pedestrian = e.object.rfind("pedestrian", 0) == 0;
    (pedestrian ? result.pedestrian_contacts : result.collisions) += 1;
    spdlog::info("collision at {:.1f} s with {}", e.time_s, e.object);
  }
  result.messages = log.message_count();
  log.Finish();
  result.bytes = static_cast<int64_t>(std::filesystem::file_size(o.out));
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.real_time_factor = result.sim_s / result.wall_s;
  if (progress) progress(driver.total_m(), driver.total_m());
  return result;
}

std::filesystem::path UnfinishedLogPath(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  p.replace_extension();
  return p.string() + ".unfinished" + out.extension().string();
}

}  // namespace sws::scenarios
