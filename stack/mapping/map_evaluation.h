// Scoring a landmark map against a world's ground truth (`sws map eval`, docs/map-files.md): a
// map landmark matches a true pole within match_radius_m, each pole at most once (closest pairs
// first); the rest are false positives, named after the nearest distractor when one is close.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "stack/io/geojson.h"
#include "stack/io/recording.h"
#include "stack/mapping/landmark.h"
#include "stack/msgs/pose.h"

namespace sws::mapping {

struct TruthPoint {
  int id = -1;
  std::string type;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
};

// A world folder's landmarks.geojson (poles) and distractors.geojson (absent: empty).
struct GroundTruth {
  std::vector<TruthPoint> poles;
  std::vector<TruthPoint> distractors;
};
GroundTruth ReadGroundTruth(const std::filesystem::path& world_dir);

struct LandmarkScore {
  int truth_count = 0;
  int matched = 0;
  int false_positives = 0;
  double recall = 0, precision = 0;
  double mean_error_m = 0, max_error_m = 0, median_error_m = 0;
  io::Json by_type = io::Json::object();             // per pole type: truth, matched, recall, mean_error_m
  io::Json false_positives_by_cause = io::Json::object();  // distractor type or "other"
  std::vector<int> missed_ids;
};

// The truth with only the poles within reach_m of the path (points along a drive, m): what a
// drive that covers part of a world could map. The distractors are kept.
GroundTruth PolesAlong(const GroundTruth& truth, const std::vector<Eigen::Vector2d>& path, double reach_m);

// The drive's true path, a point every 0.5 m, from a log's ground_truth stream; empty without one.
std::vector<Eigen::Vector2d> TruePath(const io::Recording& log);
// The same from ground-truth poses already read, in time order.
std::vector<Eigen::Vector2d> TruePath(const std::vector<msgs::PoseStamped>& truth);

LandmarkScore ScoreLandmarks(const LandmarkMap& map, const GroundTruth& truth, double match_radius_m = 0.5);

io::Json ToJson(const LandmarkScore& s);

}  // namespace sws::mapping
