#include "sim/clip/log_clip.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "robot/robot_spec.h"
#include "sim/model/model_loader.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/simulation/simulation.h"
#include "sim/vehicle/robot_mjcf.h"
#include "stack/common/error.h"
#include "stack/io/swslog_reader.h"
#include "worlds/mjcf_writer.h"
#include "worlds/world_generator.h"

namespace sws::sim {
namespace {

namespace fs = std::filesystem;

// Pose at time t, linearly interpolated between the logged ground-truth poses.
Rigid3d PoseAt(const std::vector<msgs::PoseStamped>& truth, Time t) {
  auto it = std::lower_bound(truth.begin(), truth.end(), t, [](const msgs::PoseStamped& p, Time x) { return p.stamp < x; });
  if (it == truth.begin()) return truth.front().parent_from_child;
  if (it == truth.end()) return truth.back().parent_from_child;
  const msgs::PoseStamped& b = *it;
  const msgs::PoseStamped& a = *(it - 1);
  const double u = (t - a.stamp).seconds() / std::max(1e-9, (b.stamp - a.stamp).seconds());
  return Interpolate(a.parent_from_child, b.parent_from_child, u);
}

double ServoAt(const std::vector<msgs::ServoAngle>& servo, Time t) {
  auto it = std::lower_bound(servo.begin(), servo.end(), t, [](const msgs::ServoAngle& s, Time x) { return s.stamp < x; });
  if (it == servo.end()) return servo.empty() ? 0.0 : servo.back().angle_rad;
  return it->angle_rad;
}

Rigid3d Mount(const robot::MountSpec& m) {
  return Rigid3d::FromRollPitchYaw({m.xyz_m[0], m.xyz_m[1], m.xyz_m[2]}, m.rpy_rad[0], m.rpy_rad[1], m.rpy_rad[2]);
}

struct LidarTrack {
  robot::LidarSpec spec;
  std::vector<msgs::LaserScan> scans;
};

std::string Required(const io::LogReader& log, const char* key) {
  const auto v = log.Metadata(key);
  if (!v) throw InputError(fmt::format("{}: metadata has no '{}' (not a simulated run?)", log.path().string(), key));
  return *v;
}

}  // namespace

ClipResult RenderClip(const ClipOptions& o, const std::function<void(double, double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.camera != "chase" && o.camera != "top") throw InputError(fmt::format("--camera: '{}' is not chase or top", o.camera));
  if (o.overlay != "none" && o.overlay != "lidar") throw InputError(fmt::format("--overlay: '{}' is not none or lidar", o.overlay));
  if (o.fps <= 0 || o.fps > 120) throw InputError(fmt::format("--fps: {} is not in (0, 120]", o.fps));
  const io::LogReader log(o.log);
  const worlds::WorldSpec spec = worlds::ParseWorldSpec(Required(log, "world_spec"), o.log.string() + ":world_spec");
  const worlds::World world = worlds::GenerateWorld(spec, std::stoull(Required(log, "world_seed")));
  const robot::RobotSpec robot = robot::LoadRobotSpec(robot::RobotSpecPath(Required(log, "robot")));
  const std::vector<msgs::PoseStamped> truth = log.Read<msgs::PoseStamped>("ground_truth");
  if (truth.empty()) throw InputError(fmt::format("{}: ground_truth stream is empty", o.log.string()));
  const Time begin = log.start_time() + Duration::Seconds(o.start_s);
  const Time end = o.duration_s > 0 ? std::min(log.end_time(), begin + Duration::Seconds(o.duration_s)) : log.end_time();
  if (end <= begin) throw InputError(fmt::format("--start {} s is past the end of the {:.1f} s log", o.start_s, log.duration().seconds()));
  // Only the scans the clip shows (and a margin for the latest scan at its first frame).
  const io::TimeRange shown{begin - Duration::Seconds(1.0), end + Duration::Seconds(1.0)};
  std::vector<LidarTrack> lidars;
  std::vector<msgs::ServoAngle> servo;
  if (o.overlay == "lidar") {
    for (const robot::LidarSpec& l : robot.lidars) {
      if (log.FindStream(l.name)) lidars.push_back({l, log.Read<msgs::LaserScan>(l.name, shown)});
    }
    if (log.FindStream("servo")) servo = log.Read<msgs::ServoAngle>("servo", shown);
  }

  LoadedModel loaded = LoadModelFromString(worlds::WorldToMjcf(world, RobotMjcf(robot, truth.front().parent_from_child)), "clip.xml");
  mjModel* m = loaded.model.get();
  DataPtr d(mj_makeData(m));
  const int root = mj_name2id(m, mjOBJ_JOINT, "robot_root");
  const int qadr = m->jnt_qposadr[root];
  m->vis.quality.offsamples = 0;  // no MSAA: 2.5x faster on llvmpipe, and H.264 smooths edges anyway
  OffscreenRenderer renderer(m, o.width, o.height);

  const int frames = static_cast<int>(std::floor((end - begin).seconds() * o.fps)) + 1;

  // ffmpeg reads raw RGB frames on stdin and writes the MP4 next to its final name.
  const fs::path partial = o.out.string() + ".partial.mp4";
  if (!o.out.parent_path().empty() && !fs::is_directory(o.out.parent_path())) {
    throw InputError(fmt::format("{}: cannot write: folder {} does not exist", o.out.string(), o.out.parent_path().string()));
  }
  const std::string cmd = fmt::format(
      "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s {}x{} -r {} -i - -c:v libx264 -preset veryfast "
      "-crf 23 -pix_fmt yuv420p -movflags +faststart '{}'",
      o.width, o.height, o.fps, partial.string());
  FILE* pipe = popen(cmd.c_str(), "w");
  if (!pipe) throw InputError("cannot start ffmpeg (is it installed? scripts/setup.sh installs it)");

  // The pedestrians as the simulation moved them: they gave way to the robot where the ground
  // truth has it at each decision instant.
  worlds::PedestrianCrowd crowd(world);
  const auto robot_at = [&](double t_s) { return FootprintDiscOf(robot.base, PoseAt(truth, Time::FromSeconds(t_s))); };
  double yaw_smooth = truth.front().parent_from_child.Yaw();
  ClipResult result;
  for (int f = 0; f < frames; ++f) {
    const Time t = begin + Duration::Seconds(f / o.fps);
    const Rigid3d pose = PoseAt(truth, t);
    const Eigen::Vector3d& p = pose.translation();
    const Eigen::Quaterniond& q = pose.rotation();
    d->qpos[qadr + 0] = p.x(), d->qpos[qadr + 1] = p.y(), d->qpos[qadr + 2] = p.z();
    d->qpos[qadr + 3] = q.w(), d->qpos[qadr + 4] = q.x(), d->qpos[qadr + 5] = q.y(), d->qpos[qadr + 6] = q.z();
    crowd.AdvanceTo(t.seconds(), robot_at);
    for (size_t k = 0; k < world.pedestrians.size(); ++k) {
      const Eigen::Vector2d xy = crowd.Position(k);
      const double yaw = crowd.Heading(k);
      d->mocap_pos[3 * k] = xy.x(), d->mocap_pos[3 * k + 1] = xy.y(), d->mocap_pos[3 * k + 2] = world.SurfaceElevation(xy);
      d->mocap_quat[4 * k] = std::cos(yaw / 2), d->mocap_quat[4 * k + 3] = std::sin(yaw / 2);
      d->mocap_quat[4 * k + 1] = d->mocap_quat[4 * k + 2] = 0;
    }
    mj_kinematics(m, d.get());

    // Camera: follows the robot, its heading smoothed over about a second.
    yaw_smooth += AngleDifference(pose.Yaw(), yaw_smooth) * std::min(1.0, 1.0 / o.fps);
    CameraView view;
    view.lookat = p + Eigen::Vector3d(0, 0, 0.8);
    if (o.camera == "chase") {
      // 5 m behind at 1.85 m: under the tree crowns (which start about 2 m up).
      view.distance_m = 5.0;
      view.azimuth_deg = yaw_smooth * 180 / M_PI;
      view.elevation_deg = -12;
      view.fovy_deg = 55;
    } else {
      view.distance_m = 30;
      view.azimuth_deg = 90;
      view.elevation_deg = -89.9;
      view.fovy_deg = 50;
    }
    view.znear_m = 0.1;
    view.zfar_m = 500;

    Overlay overlay;
    for (const LidarTrack& track : lidars) {
      auto it = std::upper_bound(track.scans.begin(), track.scans.end(), t,
                                 [](Time x, const msgs::LaserScan& s) { return x < s.stamp; });
      if (it == track.scans.begin()) continue;
      const msgs::LaserScan& scan = *(it - 1);
      if ((t - scan.stamp).seconds() > 0.25) continue;
      const Rigid3d base_from_mount = Mount(track.spec.mount);
      for (size_t i = 0; i < scan.size(); ++i) {
        if (!scan.IsReturn(i)) continue;
        const Time tb = scan.BeamTime(i);
        Rigid3d map_from_sensor = PoseAt(truth, tb) * base_from_mount;
        if (track.spec.nodding) {
          map_from_sensor = map_from_sensor * Rigid3d(Eigen::Vector3d::Zero(),
                                                      Eigen::Quaterniond(Eigen::AngleAxisd(-ServoAt(servo, tb), Eigen::Vector3d::UnitY())));
        }
        const double a = scan.BeamAngle(i);
        const Eigen::Vector3d hit = map_from_sensor * (Eigen::Vector3d(std::cos(a), std::sin(a), 0) * scan.ranges_m[i]);
        overlay.markers.push_back({Marker::Shape::kBox, hit, 0.03, 0.06, {1.0f, 0.15f, 0.1f, 1.0f}, ""});
      }
    }
    overlay.caption = fmt::format("{}  {}  t = {:.1f} s", spec.name, robot.name, (t - log.start_time()).seconds());
    const Image img = renderer.Render(*d, view, overlay);
    if (std::fwrite(img.rgb.data(), 1, img.rgb.size(), pipe) != img.rgb.size()) {
      pclose(pipe);
      std::error_code ec;
      fs::remove(partial, ec);
      throw InputError("ffmpeg stopped reading frames (see its message above)");
    }
    ++result.frames;
    if (progress && f % 10 == 0) progress(f, frames);
  }
  const int status = pclose(pipe);
  if (status != 0 || !fs::exists(partial)) {
    std::error_code ec;
    fs::remove(partial, ec);
    throw InputError(fmt::format("ffmpeg failed (exit status {}) writing {}", WEXITSTATUS(status), o.out.string()));
  }
  fs::rename(partial, o.out);
  result.video_s = result.frames / o.fps;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.render_fps = result.frames / result.wall_s;
  if (progress) progress(frames, frames);
  return result;
}

}  // namespace sws::sim
