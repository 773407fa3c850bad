// Accuracy of the rear lidar's pole detections on a simulated trike log (the inputs of the map
// refinement, section 4.3): every detection DetectRearPoles keeps, placed in the map with the
// ground-truth pose, against the world's true poles. Per pole type and range bin: how many, and
// the mean and spread of the error along the line of sight (a range bias pushes the refinement's
// trajectory sideways) and across it. Detections near no pole are counted by nearest distractor.
// Run: build/bin/rear_pole_detection_benchmark RUN.swslog WORLDDIR [--match-m 0.5] [--planar]
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/map_ground_truth.h"
#include "stack/common/error.h"
#include "stack/mapping/map_evaluation.h"
#include "stack/mapping/map_refinement.h"
#include "stack/mapping/trike_pose_estimation.h"

namespace {

struct Moments {
  int n = 0;
  double sum_radial = 0, sum_radial2 = 0, sum_across = 0, sum_across2 = 0;
  void Add(double radial, double across) {
    ++n;
    sum_radial += radial;
    sum_radial2 += radial * radial;
    sum_across += across;
    sum_across2 += across * across;
  }
  double Mean(double s) const { return n ? s / n : 0.0; }
  double Sd(double s, double s2) const { return n > 1 ? std::sqrt(std::max(0.0, s2 / n - std::pow(s / n, 2))) : 0.0; }
  nlohmann::json Json() const {
    const auto r = [](double v) { return std::round(v * 1e4) / 1e4; };
    return {{"detections", n},
            {"radial_mean_m", r(Mean(sum_radial))},
            {"radial_sd_m", r(Sd(sum_radial, sum_radial2))},
            {"across_mean_m", r(Mean(sum_across))},
            {"across_sd_m", r(Sd(sum_across, sum_across2))}};
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Rear-lidar pole detections against a simulated world's true poles"};
  std::string log_path, world_dir;
  double match_m = 0.5;
  app.add_option("log", log_path, "Trike run log (.swslog, simulated: needs ground_truth)")->required();
  app.add_option("world", world_dir, "World folder from `sws world generate` (landmarks.geojson)")->required();
  app.add_option("--match-m", match_m, "A detection belongs to the nearest true pole within this distance");
  bool planar = false;
  app.add_flag("--planar", planar, "Place detections with the 2D pose (x, y, yaw) as the map smoother does, not the 3D one");
  CLI11_PARSE(app, argc, argv);
  try {
    using namespace sws;
    using namespace sws::mapping;
    const io::LogReader log(log_path);
    const TrikeStreams streams;
    const TrikeGeometry geometry = ReadTrikeGeometry(log, streams);
    const PoseTrack track = sws::scenarios::GroundTruthPoseTrack(log, streams);
    const GroundTruth truth = ReadGroundTruth(world_dir);
    const MapRefinementConfig config;
    RearDetectionStats stats;
    const std::vector<RearScan> scans = DetectRearPoles(log, geometry, track, config, streams, &stats);
    const Rigid3d& base_from_sensor = geometry.BaseFromSensor(streams.lidar_rear);

    std::map<std::string, Moments> by_type, by_range;
    Moments all;
    std::map<std::string, int> unmatched;
    for (const RearScan& scan : scans) {
      const Rigid3d map_from_sensor = track.At(scan.stamp).MapFromBase() * base_from_sensor;
      const Eigen::Vector2d sensor = map_from_sensor.translation().head<2>();
      for (const Observation& z : scan.detections) {
        const Eigen::Vector3d in_sensor(z.range_m * std::cos(z.bearing_rad), z.range_m * std::sin(z.bearing_rad), 0.0);
        const Eigen::Vector2d at =
            planar ? track.At(scan.stamp).MapFromBase2d() * Rigid2d(base_from_sensor.translation().head<2>(), base_from_sensor.Yaw()) *
                         in_sensor.head<2>()
                   : (map_from_sensor * in_sensor).head<2>();
        const TruthPoint* pole = nullptr;
        double best = match_m;
        for (const TruthPoint& p : truth.poles)
          if ((p.position_m - at).norm() < best) best = (p.position_m - at).norm(), pole = &p;
        if (!pole) {
          std::string cause = "other";
          double nearest = 1.0;
          for (const TruthPoint& d : truth.distractors)
            if ((d.position_m - at).norm() < nearest) nearest = (d.position_m - at).norm(), cause = d.type;
          ++unmatched[cause];
          continue;
        }
        const Eigen::Vector2d sight = (pole->position_m - sensor).normalized();
        const Eigen::Vector2d e = at - pole->position_m;
        const double radial = e.dot(sight), across = sight.x() * e.y() - sight.y() * e.x();
        all.Add(radial, across);
        by_type[pole->type].Add(radial, across);
        const int bin = std::min(3, static_cast<int>(z.range_m / 2.0));
        by_range[std::to_string(2 * bin) + "-" + std::to_string(2 * bin + 2) + " m"].Add(radial, across);
      }
    }
    std::printf("%-16s %8s %10s %8s %10s %8s\n", "group", "n", "radial", "sd", "across", "sd");
    const auto row = [](const std::string& name, const Moments& m) {
      std::printf("%-16s %8d %+10.4f %8.4f %+10.4f %8.4f\n", name.c_str(), m.n, m.Mean(m.sum_radial),
                  m.Sd(m.sum_radial, m.sum_radial2), m.Mean(m.sum_across), m.Sd(m.sum_across, m.sum_across2));
    };
    row("all", all);
    for (const auto& [k, m] : by_type) row(k, m);
    for (const auto& [k, m] : by_range) row(k, m);
    nlohmann::json out = {{"scans", stats.scans}, {"kept", stats.detections}, {"ground_rejected", stats.ground_rejected},
                          {"moving_rejected", stats.moving_rejected}, {"all", all.Json()}, {"unmatched", unmatched}};
    for (const auto& [k, m] : by_type) out["by_type"][k] = m.Json();
    for (const auto& [k, m] : by_range) out["by_range"][k] = m.Json();
    std::printf("%s\n", out.dump().c_str());
  } catch (const sws::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
