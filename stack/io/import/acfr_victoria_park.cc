#include "stack/io/import/acfr_victoria_park.h"

#include <fmt/format.h>

#include <numbers>

#include "stack/common/error.h"
#include "stack/io/swslog_writer.h"

namespace sws::io::import {
namespace fs = std::filesystem;

namespace {

constexpr const char* kDataset = "Victoria Park";
const char* const kOdometry = "text/odometry.txt";
const char* const kGps = "text/gps.txt";
const char* const kTrees = "tree_detections/measurements.dat";

}  // namespace

VictoriaParkData ReadVictoriaPark(const fs::path& dir) {
  CheckDatasetFiles(dir, {kOdometry, kGps, kTrees}, kDataset);
  VictoriaParkData data;

  const fs::path odometry_file = dir / kOdometry;
  const std::vector<TextRow> odometry = ReadTextTable(odometry_file, 3);  // t_s speed_mps steering_rad
  CheckTimesIncrease(odometry_file, odometry, false);
  data.odometry.reserve(odometry.size());
  for (const TextRow& r : odometry) data.odometry.push_back({DatasetTime(r.values[0]), r.values[1], r.values[2]});

  const fs::path gps_file = dir / kGps;
  const std::vector<TextRow> gps = ReadTextTable(gps_file, 3);  // t_s east_m north_m
  CheckTimesIncrease(gps_file, gps, false);
  data.gps.reserve(gps.size());
  for (const TextRow& r : gps) data.gps.push_back({DatasetTime(r.values[0]), {r.values[1], r.values[2]}, r.line});

  // One row per tree: t_s range_m bearing_rad (laser frame: 0 = right, pi/2 = ahead) diameter_m;
  // rows of one scan share its time.
  const fs::path trees_file = dir / kTrees;
  const std::vector<TextRow> trees = ReadTextTable(trees_file, 4);
  CheckTimesIncrease(trees_file, trees, true);
  for (const TextRow& r : trees) {
    const double range = r.values[1], bearing = r.values[2], diameter = r.values[3];
    if (range <= 0.0) throw InputError(fmt::format("{}:{}: range {} m is not positive", trees_file.string(), r.line, range));
    if (bearing < 0.0 || bearing > std::numbers::pi) {
      throw InputError(fmt::format("{}:{}: bearing {} rad is outside [0, pi]", trees_file.string(), r.line, bearing));
    }
    if (diameter < 0.0) {
      throw InputError(fmt::format("{}:{}: diameter {} m is negative", trees_file.string(), r.line, diameter));
    }
    const Time t = DatasetTime(r.values[0]);
    if (data.trees.empty() || data.trees.back().stamp != t) data.trees.push_back({t, "lidar", {}});
    data.trees.back().detections.push_back({range, bearing - std::numbers::pi / 2, diameter / 2});
  }
  return data;
}

ImportSummary ImportVictoriaPark(const fs::path& dir, const fs::path& out) {
  const VictoriaParkData data = ReadVictoriaPark(dir);  // all input checked before any output
  const MapFrame frame(kVictoriaParkPlaceholderOrigin);
  LogMetadata meta;
  meta.world = "victoria_park";
  meta.robot = "acfr_ute";
  meta.clock = "sim";
  meta.created_by = "sws import victoria-park";
  meta.extra["dataset"] =
      "Sydney Victoria Park (ACFR; J. Guivant, E. Nebot): dead reckoning, raw GPS, ACFR tree detections";
  meta.extra["dataset_clock"] = "seconds from the first GPS fix: t_s = (t_ms - 20967) / 1000";
  meta.extra["map_origin"] = OriginJson(kVictoriaParkPlaceholderOrigin).dump();
  meta.extra["map_origin_note"] = "placeholder: the local east/north frame's true origin is not recorded";
  meta.extra["vehicle"] = UteGeometry{}.Json().dump();
  meta.sensor_configs["gps"] = {{"sigma_horizontal_m", kVictoriaParkGpsSigmaM}, {"outliers", "kept, none marked invalid"}};
  meta.sensor_configs["trees"] = {{"detector", "ACFR detectTreesI16.m"},
                                  {"bearing", "REP-103 in the laser frame (file bearing - pi/2)"},
                                  {"radius_m", "diameter / 2"}};

  LogWriter log(out, meta);
  log.AddStream("odometry", MessageType::kSpeedSteering, "base_link");
  log.AddStream("gps", MessageType::kGpsFix, "gps");
  log.AddStream("trees", MessageType::kPoleDetections, "lidar");
  for (const msgs::SpeedSteering& m : data.odometry) log.Write("odometry", m);
  for (const LocalFix& f : data.gps) log.Write("gps", ToGpsFix(f, frame, kVictoriaParkGpsSigmaM));
  for (const msgs::PoleDetections& m : data.trees) log.Write("trees", m);
  log.Finish();

  ImportSummary s;
  s.out = out;
  s.Add("odometry", data.odometry);
  s.Add("gps", data.gps);
  s.Add("trees", data.trees);
  return s;
}

}  // namespace sws::io::import
