#include "stack/io/import/range_bearing.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "stack/common/error.h"
#include "stack/io/swslog_writer.h"
#include "stack/msgs/pole_detections.h"
#include "stack/msgs/pose.h"
#include "stack/msgs/velocity_command.h"

namespace sws::io::import {

namespace fs = std::filesystem;

ImportSummary ImportRangeBearing(const RangeBearingFiles& files, const fs::path& out) {
  // Everything is read and checked before anything is written.
  if (files.wheelbase_m && !(*files.wheelbase_m > 0))
    throw InputError(fmt::format("--wheelbase: {} m is not a positive length", *files.wheelbase_m));
  std::vector<msgs::VelocityCommand> odometry;
  const std::vector<TextRow> odo_rows = ReadTextTable(files.odometry, 3);
  CheckTimesIncrease(files.odometry, odo_rows, false);
  for (const TextRow& r : odo_rows) {
    const double w = files.wheelbase_m ? r.values[1] * std::tan(r.values[2]) / *files.wheelbase_m : r.values[2];
    odometry.push_back({DatasetTime(r.values[0]), r.values[1], w});
  }

  nlohmann::ordered_json landmarks = nlohmann::ordered_json::array();
  const std::vector<TextRow> lm_rows = ReadTextTable(files.landmarks, 3, 4);
  std::set<int> ids;
  for (const TextRow& r : lm_rows) {
    const int id = static_cast<int>(r.values[0]);
    if (r.values[0] != id || id < 0) throw InputError(fmt::format("{}:{}: id {} is not a non-negative integer", files.landmarks.string(), r.line, r.values[0]));
    if (!ids.insert(id).second) throw InputError(fmt::format("{}:{}: landmark id {} appears twice", files.landmarks.string(), r.line, id));
    const double radius = r.values.size() > 3 ? r.values[3] : -1.0;
    landmarks.push_back({{"id", id}, {"x_m", r.values[1]}, {"y_m", r.values[2]}, {"radius_m", radius}});
  }

  std::vector<msgs::PoleDetections> poles;
  int64_t with_id = 0, other_ids = 0;
  const std::vector<TextRow> obs_rows = ReadTextTable(files.observations, 4, 5);
  CheckTimesIncrease(files.observations, obs_rows, true);
  for (const TextRow& r : obs_rows) {
    if (!(r.values[2] > 0)) throw InputError(fmt::format("{}:{}: range {} m is not positive", files.observations.string(), r.line, r.values[2]));
    const int id = static_cast<int>(r.values[1]);
    if (r.values[1] != id || id < -1)
      throw InputError(fmt::format("{}:{}: landmark id {} is not an integer >= -1", files.observations.string(), r.line, r.values[1]));
    with_id += id >= 0;
    other_ids += id >= 0 && !ids.contains(id);
    const Time t = DatasetTime(r.values[0]);
    if (poles.empty() || poles.back().stamp != t) poles.push_back({t, "sensor", {}});
    poles.back().detections.push_back({r.values[2], r.values[3], r.values.size() > 4 ? r.values[4] : -1.0, id});
  }

  std::vector<msgs::PoseStamped> truth;
  if (files.ground_truth) {
    const std::vector<TextRow> gt_rows = ReadTextTable(*files.ground_truth, 4);
    CheckTimesIncrease(*files.ground_truth, gt_rows, false);
    for (const TextRow& r : gt_rows) {
      msgs::PoseStamped p;
      p.stamp = DatasetTime(r.values[0]);
      p.parent_from_child = Rigid3d::FromRollPitchYaw({r.values[1], r.values[2], 0.0}, 0.0, 0.0, r.values[3]);
      truth.push_back(p);
    }
  }

  LogMetadata meta;
  meta.world = "range_bearing";
  meta.robot = "range_bearing";
  meta.clock = "sim";
  meta.created_by = "sws import range-bearing";
  meta.extra["dataset"] = fmt::format("range-bearing files: {}, {}, {}{}", files.odometry.string(), files.observations.string(),
                                      files.landmarks.string(), files.ground_truth ? ", " + files.ground_truth->string() : "");
  meta.extra["landmarks"] = landmarks.dump();
  meta.extra["map_origin"] = OriginJson(kRangeBearingOrigin).dump();
  meta.extra["map_origin_note"] = "placeholder: the files are in local metres";
  if (!files.robot_json.empty()) meta.extra["range_bearing_robot"] = files.robot_json;
  if (files.wheelbase_m) meta.extra["wheelbase_m"] = fmt::format("{}", *files.wheelbase_m);
  LogWriter log(out, meta);
  log.AddStream("odometry", MessageType::kVelocityCommand, "base_link");
  log.AddStream("poles", MessageType::kPoleDetections, "sensor");
  if (files.ground_truth) log.AddStream("ground_truth", MessageType::kPoseStamped, "map", "base_link");
  for (const msgs::VelocityCommand& m : odometry) log.Write("odometry", m);
  for (const msgs::PoleDetections& m : poles) log.Write("poles", m);
  for (const msgs::PoseStamped& m : truth) log.Write("ground_truth", m);
  log.Finish();

  ImportSummary s;
  s.out = out;
  s.Add("odometry", odometry);
  s.Add("poles", poles);
  if (files.ground_truth) s.Add("ground_truth", truth);
  s.stream_counts["observations_with_id"] = with_id;
  s.stream_counts["observations_of_other_ids"] = other_ids;
  return s;
}

}  // namespace sws::io::import
