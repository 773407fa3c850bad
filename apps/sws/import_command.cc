// sws import car-park / victoria-park / range-bearing: real recordings into .swslog run logs
// (docs/datasets.md). The dataset folder is checked in full before anything is written.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "apps/sws/commands.h"
#include "stack/io/import/acfr_car_park.h"
#include "stack/io/import/acfr_victoria_park.h"
#include "stack/io/import/range_bearing.h"
#include "stack/localization/range_bearing_robot.h"

namespace sws::app {

namespace {

struct ImportOptions {
  std::filesystem::path dir;
  std::filesystem::path out;
};

void PrintSummary(const io::import::ImportSummary& s, const char* dataset) {
  std::printf("imported %s: %.1f s (%.3f .. %.3f s)", dataset, s.end_s - s.start_s, s.start_s, s.end_s);
  for (const auto& [name, count] : s.stream_counts) std::printf(", %s %lld", name.c_str(), static_cast<long long>(count));
  std::printf(" -> %s\n", s.out.string().c_str());
  std::printf("%s\n", s.Json().dump().c_str());
}

}  // namespace

void AddImportCommand(CLI::App& app) {
  CLI::App* import = app.add_subcommand("import", "Import real datasets into run logs (.swslog)");
  import->require_subcommand(1);

  auto car = std::make_shared<ImportOptions>();
  CLI::App* car_park = import->add_subcommand(
      "car-park", "ACFR Car Park: odometry, lidar (with tape flags as intensities), RTK GPS, surveyed poles");
  car_park->add_option("dir", car->dir, "Dataset folder (holds text/laser.txt, ...)")->required();
  car_park->add_option("--out", car->out, "Output log (.swslog); written only when complete")->required();
  car_park->callback([car] { PrintSummary(io::import::ImportCarPark(car->dir, car->out), "ACFR Car Park"); });

  auto vp = std::make_shared<ImportOptions>();
  CLI::App* victoria = import->add_subcommand(
      "victoria-park", "Sydney Victoria Park: odometry, raw GPS, the ACFR tree detections");
  victoria->add_option("dir", vp->dir, "Dataset folder (holds text/odometry.txt, tree_detections/, ...)")->required();
  victoria->add_option("--out", vp->out, "Output log (.swslog); written only when complete")->required();
  victoria->callback([vp] { PrintSummary(io::import::ImportVictoriaPark(vp->dir, vp->out), "Victoria Park"); });

  struct RangeBearingOptions {
    io::import::RangeBearingFiles files;
    std::filesystem::path ground_truth, out, sensor;
    double wheelbase_m = 0.0;
  };
  auto rb = std::make_shared<RangeBearingOptions>();
  CLI::App* range_bearing = import->add_subcommand(
      "range-bearing", "Your own dataset: odometry, range-bearing landmark observations, landmarks, ground truth (docs/datasets.md)");
  range_bearing->add_option("--odometry", rb->files.odometry, "t_s v_mps w_radps (or t_s v_mps steer_rad with --wheelbase)")->required();
  range_bearing->add_option("--observations", rb->files.observations, "t_s landmark_id range_m bearing_rad [radius_m]")->required();
  range_bearing->add_option("--landmarks", rb->files.landmarks, "id x_m y_m [radius_m]")->required();
  range_bearing->add_option("--groundtruth", rb->ground_truth, "t_s x_m y_m theta_rad");
  CLI::Option* wheelbase = range_bearing->add_option("--wheelbase", rb->wheelbase_m, "Wheelbase (m): the odometry's third column is a steering angle");
  range_bearing->add_option("--sensor", rb->sensor,
                            "Sensor and odometry description YAML (docs/range-bearing.md; `sws calibrate` fits one); stored in "
                            "the log for `sws localize` (the defaults when absent)");
  range_bearing->add_option("--out", rb->out, "Output log (.swslog); written only when complete")->required();
  range_bearing->callback([rb, wheelbase] {
    if (!rb->ground_truth.empty()) rb->files.ground_truth = rb->ground_truth;
    if (wheelbase->count() > 0) rb->files.wheelbase_m = rb->wheelbase_m;
    localization::RangeBearingRobot robot;
    if (!rb->sensor.empty()) robot = LoadConfigFile<localization::RangeBearingRobot>(rb->sensor);
    if (!rb->sensor.empty() && robot.source == "defaults") robot.source = rb->sensor.string();
    rb->files.robot_json = JsonArchive::ToJson(robot).dump();
    PrintSummary(io::import::ImportRangeBearing(rb->files, rb->out), "range-bearing files");
  });
}

}  // namespace sws::app
