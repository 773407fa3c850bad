#include "stack/mapping/map_evaluation.h"

#include <algorithm>
#include <cmath>

#include "stack/common/error.h"
#include "stack/mapping/map_files.h"
#include "stack/common/rounding.h"
#include "stack/msgs/pose.h"

namespace sws::mapping {

namespace {

std::vector<TruthPoint> ReadPoints(const std::filesystem::path& file) {
  const io::Json j = ReadJsonFile(file);
  if (!j.contains("features") || !j["features"].is_array()) throw InputError(file.string() + ": no 'features' array");
  std::vector<TruthPoint> out;
  int index = 0;
  for (const io::Json& f : j["features"]) {
    const std::string where = file.string() + ": features[" + std::to_string(index++) + "]";
    const io::Json& p = f.value("properties", io::Json::object());
    if (!p.contains("x_m") || !p.contains("y_m") || !p["x_m"].is_number() || !p["y_m"].is_number())
      throw InputError(where + ": properties x_m, y_m missing");
    TruthPoint t;
    t.id = p.value("id", -1);
    t.type = p.value("type", std::string("pole"));
    t.position_m = {p["x_m"].get<double>(), p["y_m"].get<double>()};
    out.push_back(t);
  }
  return out;
}


}  // namespace

GroundTruth ReadGroundTruth(const std::filesystem::path& world_dir) {
  if (!std::filesystem::is_directory(world_dir))
    throw InputError(world_dir.string() + ": not a folder (give the output folder of `sws world generate`)");
  GroundTruth t;
  t.poles = ReadPoints(world_dir / "landmarks.geojson");
  if (std::filesystem::exists(world_dir / "distractors.geojson")) t.distractors = ReadPoints(world_dir / "distractors.geojson");
  return t;
}

GroundTruth PolesAlong(const GroundTruth& truth, const std::vector<Eigen::Vector2d>& path, double reach_m) {
  GroundTruth out;
  out.distractors = truth.distractors;
  for (const TruthPoint& p : truth.poles)
    if (std::any_of(path.begin(), path.end(), [&](const Eigen::Vector2d& x) { return (x - p.position_m).norm() <= reach_m; }))
      out.poles.push_back(p);
  return out;
}

std::vector<Eigen::Vector2d> TruePath(const io::Recording& log) {
  if (!log.FindStream("ground_truth")) return {};
  return TruePath(log.Read<msgs::PoseStamped>("ground_truth"));
}

std::vector<Eigen::Vector2d> TruePath(const std::vector<msgs::PoseStamped>& truth) {
  std::vector<Eigen::Vector2d> path;
  for (const msgs::PoseStamped& p : truth) {
    const Eigen::Vector2d xy = p.parent_from_child.translation().head<2>();
    if (path.empty() || (xy - path.back()).norm() >= 0.5) path.push_back(xy);
  }
  return path;
}

LandmarkScore ScoreLandmarks(const LandmarkMap& map, const GroundTruth& truth, double match_radius_m) {
  struct Pair {
    double d;
    size_t landmark, pole;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < map.size(); ++i)
    for (size_t j = 0; j < truth.poles.size(); ++j) {
      const double d = (map[i].position_m - truth.poles[j].position_m).norm();
      if (d <= match_radius_m) pairs.push_back({d, i, j});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d != b.d ? a.d < b.d : (a.landmark != b.landmark ? a.landmark < b.landmark : a.pole < b.pole);
  });
  std::vector<int> pole_of(map.size(), -1), landmark_of(truth.poles.size(), -1);
  std::vector<double> errors;
  for (const Pair& p : pairs) {
    if (pole_of[p.landmark] >= 0 || landmark_of[p.pole] >= 0) continue;
    pole_of[p.landmark] = static_cast<int>(p.pole);
    landmark_of[p.pole] = static_cast<int>(p.landmark);
  }
  LandmarkScore s;
  s.truth_count = static_cast<int>(truth.poles.size());
  std::map<std::string, std::vector<double>> type_errors;
  std::map<std::string, int> type_truth;
  for (size_t j = 0; j < truth.poles.size(); ++j) {
    ++type_truth[truth.poles[j].type];
    if (landmark_of[j] < 0) {
      s.missed_ids.push_back(truth.poles[j].id);
      continue;
    }
    const double e = (map[landmark_of[j]].position_m - truth.poles[j].position_m).norm();
    errors.push_back(e);
    type_errors[truth.poles[j].type].push_back(e);
  }
  s.matched = static_cast<int>(errors.size());
  s.false_positives = static_cast<int>(map.size()) - s.matched;
  s.recall = s.truth_count > 0 ? static_cast<double>(s.matched) / s.truth_count : 0.0;
  s.precision = map.empty() ? 0.0 : static_cast<double>(s.matched) / static_cast<double>(map.size());
  if (!errors.empty()) {
    double sum = 0;
    for (double e : errors) sum += e;
    s.mean_error_m = sum / static_cast<double>(errors.size());
    s.max_error_m = *std::max_element(errors.begin(), errors.end());
    std::vector<double> sorted = errors;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    s.median_error_m = sorted[sorted.size() / 2];
  }
  for (const auto& [type, n] : type_truth) {
    const std::vector<double>& e = type_errors[type];
    double sum = 0;
    for (double v : e) sum += v;
    s.by_type[type] = {{"truth", n},
                       {"matched", e.size()},
                       {"recall", RoundTo(static_cast<double>(e.size()) / n, 1e-4)},
                       {"mean_error_m", RoundTo(e.empty() ? 0.0 : sum / static_cast<double>(e.size()), 1e-4)}};
  }
  for (size_t i = 0; i < map.size(); ++i) {
    if (pole_of[i] >= 0) continue;
    std::string cause = "other";
    double best = 0.75;  // a false positive is blamed on a distractor this close
    for (const TruthPoint& d : truth.distractors) {
      const double dist = (d.position_m - map[i].position_m).norm();
      if (dist < best) {
        best = dist;
        cause = d.type;
      }
    }
    if (cause == "other") {
      for (const TruthPoint& p : truth.poles)
        if ((p.position_m - map[i].position_m).norm() < 1.5) cause = "near_pole";  // a duplicate or a far miss
    }
    s.false_positives_by_cause[cause] = s.false_positives_by_cause.value(cause, 0) + 1;
  }
  return s;
}

io::Json ToJson(const LandmarkScore& s) {
  return {{"truth_count", s.truth_count},
          {"matched", s.matched},
          {"recall", RoundTo(s.recall, 1e-4)},
          {"false_positives", s.false_positives},
          {"precision", RoundTo(s.precision, 1e-4)},
          {"mean_error_m", RoundTo(s.mean_error_m, 1e-4)},
          {"median_error_m", RoundTo(s.median_error_m, 1e-4)},
          {"max_error_m", RoundTo(s.max_error_m, 1e-4)},
          {"by_type", s.by_type},
          {"false_positives_by_cause", s.false_positives_by_cause},
          {"missed_ids", s.missed_ids}};
}

}  // namespace sws::mapping
