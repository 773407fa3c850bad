// Pole detection quality on the real ACFR Car Park set (../shared/datasets/acfr_car_park):
// the 2D scan pole detector (stack/perception/scan_pole_detector.h; the paper's defaults, the
// CarPark presets per scan, and the same confirmed over consecutive scans by ScanPoleConfirmer
// with poses from the odometry alone) and a plain range-jump baseline, in one run, against two
// references:
//
// - the reflective-tape flags (SOURCE.md's rule: runs of beams with intensity > 0 and
//   1 m < range < 30 m, a run may skip one beam; the run's mean range and mean beam angle; 906
//   in 505 scans). A detection matches a flagged run of the same scan when the two points are
//   within --match-m (0.3 m) in the sensor frame, one to one, nearest pairs first.
//   recall = matched runs / runs; precision_flags = matched detections / detections.
// - the 15 surveyed poles: each detection is placed in the world with the laser's pose from the
//   RTK-grade GPS (the antenna sits at the laser) and a heading from the odometry's yaw, aligned
//   to the GPS course (corrected for the slip angle at the laser) over a 2 s window.
//   precision_poles = detections within --match-m of a surveyed pole / detections;
//   median_pole_error_m = median distance of the flag-matched detections to their nearest pole.
//
// Detectors see no intensities. Prints a table, then one JSON line per detector (the last lines).
// --sweep prints a grid around the CarPark presets instead (docs/datasets.md).
// Run: build/bin/car_park_benchmark [--data DIR] [--match-m 0.3] [--sweep]
// Exits 0 with a SKIP message when the dataset is absent.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stack/common/statistics.h"
#include "stack/common/angle.h"
#include "stack/common/error.h"
#include "stack/common/rigid_transform.h"
#include "stack/io/import/acfr_car_park.h"
#include "stack/localization/bicycle_model.h"
#include "stack/perception/scan_pole_detector.h"

namespace sws {
namespace {
namespace fs = std::filesystem;
using io::import::CarParkData;
using Points = std::vector<Eigen::Vector2d>;  // sensor frame, per scan

Eigen::Vector2d Polar(double range, double angle) { return range * Eigen::Vector2d(std::cos(angle), std::sin(angle)); }

// SOURCE.md's reference rule on the tape flags.
Points FlaggedRuns(const msgs::LaserScan& scan) {
  Points out;
  const int n = static_cast<int>(scan.size());
  auto flagged = [&](int i) {
    const float r = scan.ranges_m[static_cast<size_t>(i)];
    return scan.intensities[static_cast<size_t>(i)] > 0 && r > 1.0f && r < 30.0f;
  };
  for (int i = 0; i < n;) {
    if (!flagged(i)) {
      ++i;
      continue;
    }
    double sum_r = 0, sum_a = 0;
    int count = 0, last = i;
    for (int j = i; j < n && j <= last + 2; ++j) {  // a run may skip one beam
      if (!flagged(j)) continue;
      sum_r += scan.ranges_m[static_cast<size_t>(j)];
      sum_a += scan.BeamAngle(static_cast<size_t>(j));
      ++count;
      last = j;
    }
    out.push_back(Polar(sum_r / count, sum_a / count));
    i = last + 1;
  }
  return out;
}

// The plain range-jump baseline: runs of consecutive returns without a jump of jump_m between
// neighbours, standing in front of both neighbours by jump_m (or a no-return), at most
// max_width_m wide, 1 m < range < 30 m; the mean point.
Points RangeJump(const msgs::LaserScan& scan, double jump_m, double max_width_m) {
  Points out;
  const int n = static_cast<int>(scan.size());
  auto r = [&](int i) { return static_cast<double>(scan.ranges_m[static_cast<size_t>(i)]); };
  auto point = [&](int i) { return Polar(r(i), scan.BeamAngle(static_cast<size_t>(i))); };
  for (int i = 0; i < n;) {
    if (!scan.IsReturn(static_cast<size_t>(i))) {
      ++i;
      continue;
    }
    int j = i;
    while (j + 1 < n && scan.IsReturn(static_cast<size_t>(j + 1)) && std::abs(r(j + 1) - r(j)) < jump_m) ++j;
    const bool left_free = i > 0 && (!scan.IsReturn(static_cast<size_t>(i - 1)) || r(i - 1) > r(i) + jump_m);
    const bool right_free = j + 1 < n && (!scan.IsReturn(static_cast<size_t>(j + 1)) || r(j + 1) > r(j) + jump_m);
    if (left_free && right_free && (point(j) - point(i)).norm() <= max_width_m) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (int k = i; k <= j; ++k) mean += point(k);
      mean /= (j - i + 1);
      if (mean.norm() > 1.0 && mean.norm() < 30.0) out.push_back(mean);
    }
    i = j + 1;
  }
  return out;
}

// The laser's pose in the survey frame at each scan (see the header comment).
std::vector<Rigid2d> LaserPoses(const CarParkData& d) {
  const localization::BicycleModel model;
  const double L = model.config().wheelbase_m, a = 3.78, b = 0.50;
  const Eigen::Vector2d laser_from_antenna(3.78 - 3.75, 0.0);
  // Odometry yaw, integrated.
  std::vector<double> yaw(d.odometry.size(), 0.0);
  for (size_t i = 1; i < d.odometry.size(); ++i) {
    const auto& p = d.odometry[i - 1];
    yaw[i] = yaw[i - 1] + model.YawRate(p.speed_mps, p.steering_rad) * (d.odometry[i].stamp - p.stamp).seconds();
  }
  auto odometry_at = [&](Time t, auto field) {  // linear interpolation over the odometry times
    auto it = std::lower_bound(d.odometry.begin(), d.odometry.end(), t,
                               [](const msgs::SpeedSteering& m, Time x) { return m.stamp < x; });
    if (it == d.odometry.begin()) return field(0);
    if (it == d.odometry.end()) return field(d.odometry.size() - 1);
    const size_t k = static_cast<size_t>(it - d.odometry.begin());
    const double u = (t - d.odometry[k - 1].stamp).seconds() / (d.odometry[k].stamp - d.odometry[k - 1].stamp).seconds();
    return (1 - u) * field(k - 1) + u * field(k);
  };
  auto yaw_at = [&](Time t) { return odometry_at(t, [&](size_t k) { return yaw[k]; }); };
  auto steer_at = [&](Time t) { return odometry_at(t, [&](size_t k) { return d.odometry[k].steering_rad; }); };
  // Heading offsets from the GPS course, slip-corrected: the laser moves at atan2(a k, 1 - b k)
  // from the body axis, k = tan(steer) / L.
  struct Offset {
    double t, offset, weight;
  };
  std::vector<Offset> offsets;
  for (size_t i = 2; i + 2 < d.gps.size(); ++i) {
    const Eigen::Vector2d delta = d.gps[i + 2].east_north_m - d.gps[i - 2].east_north_m;
    if (delta.norm() < 0.3) continue;
    const double k = std::tan(steer_at(d.gps[i].stamp)) / L;
    const double heading = std::atan2(delta.y(), delta.x()) - std::atan2(a * k, 1 - b * k);
    offsets.push_back({d.gps[i].stamp.seconds(), WrapAngle(heading - yaw_at(d.gps[i].stamp)), delta.squaredNorm()});
  }
  auto offset_at = [&](double t) {
    double s = 0, c = 0;
    for (const Offset& o : offsets) {
      const double w = o.weight * std::exp(-0.5 * std::pow((t - o.t) / 2.0, 2));
      s += w * std::sin(o.offset);
      c += w * std::cos(o.offset);
    }
    return std::atan2(s, c);
  };
  auto antenna_at = [&](Time t) {
    auto it = std::lower_bound(d.gps.begin(), d.gps.end(), t, [](const auto& f, Time x) { return f.stamp < x; });
    if (it == d.gps.begin()) return d.gps.front().east_north_m;
    if (it == d.gps.end()) return d.gps.back().east_north_m;
    const auto& q = *it;
    const auto& p = *(it - 1);
    const double u = (t - p.stamp).seconds() / (q.stamp - p.stamp).seconds();
    return Eigen::Vector2d((1 - u) * p.east_north_m + u * q.east_north_m);
  };
  std::vector<Rigid2d> poses;
  for (const msgs::LaserScan& s : d.scans) {
    const double heading = WrapAngle(yaw_at(s.stamp) + offset_at(s.stamp.seconds()));
    poses.emplace_back(antenna_at(s.stamp) + Eigen::Rotation2Dd(heading) * laser_from_antenna, heading);
  }
  return poses;
}

// The laser's pose at each scan from the odometry alone (for ScanPoleConfirmer; the GPS is kept
// for scoring): the rear-axle centre integrated with the bicycle model, then the laser offset.
std::vector<Rigid2d> OdometryLaserPoses(const CarParkData& d) {
  const localization::BicycleModel model;
  const Rigid2d axle_from_laser(Eigen::Vector2d(3.78, 0.50), 0.0);
  std::vector<Rigid2d> poses;
  Rigid2d odom_from_axle;
  size_t k = 0;  // next odometry sample
  Time t = d.odometry.empty() ? Time() : d.odometry.front().stamp;
  for (const msgs::LaserScan& s : d.scans) {
    while (k < d.odometry.size() && d.odometry[k].stamp <= s.stamp) {  // hold each sample until the next one
      if (k > 0) {
        const auto& p = d.odometry[k - 1];
        odom_from_axle = odom_from_axle * model.Increment(p.speed_mps, p.steering_rad, d.odometry[k].stamp - t).previous_from_current;
      }
      t = d.odometry[k].stamp;
      ++k;
    }
    Rigid2d at_scan = odom_from_axle;
    if (k > 0 && s.stamp > t) {
      const auto& p = d.odometry[k - 1];
      at_scan = at_scan * model.Increment(p.speed_mps, p.steering_rad, s.stamp - t).previous_from_current;
    }
    poses.push_back(at_scan * axle_from_laser);
  }
  return poses;
}

struct Score {
  std::string name;
  int64_t detections = 0, references = 0, matched = 0, on_pole = 0;
  double recall = 0, precision_flags = 0, precision_poles = 0, median_pole_error_m = 0, median_on_pole_error_m = 0;
  nlohmann::ordered_json Json() const {
    return {{"detector", name},
            {"detections", detections},
            {"flagged_runs", references},
            {"matched", matched},
            {"recall", recall},
            {"precision_flags", precision_flags},
            {"precision_poles", precision_poles},
            {"median_pole_error_m", median_pole_error_m},
            {"median_on_pole_error_m", median_on_pole_error_m}};
  }
};

struct Bench {
  const CarParkData& data;
  std::vector<Points> reference;
  std::vector<Rigid2d> poses;
  double match_m;

  double NearestPole(const Eigen::Vector2d& world) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : data.poles) best = std::min(best, (p.east_north_m - world).norm());
    return best;
  }

  Score Run(const std::string& name, const std::function<Points(const msgs::LaserScan&)>& detect) const {
    return RunSequence(name, [&](size_t, const msgs::LaserScan& s) { return detect(s); });
  }
  // For detectors with state across scans: called once per scan, in order, with its index.
  Score RunSequence(const std::string& name, const std::function<Points(size_t, const msgs::LaserScan&)>& detect) const {
    Score s;
    s.name = name;
    std::vector<double> matched_errors, on_pole_errors;
    for (size_t k = 0; k < data.scans.size(); ++k) {
      const Points found = detect(k, data.scans[k]);
      const Points& ref = reference[k];
      s.detections += static_cast<int64_t>(found.size());
      s.references += static_cast<int64_t>(ref.size());
      struct Pair {
        double d;
        size_t i, j;
      };
      std::vector<Pair> pairs;
      for (size_t i = 0; i < found.size(); ++i) {
        for (size_t j = 0; j < ref.size(); ++j) {
          const double dist = (found[i] - ref[j]).norm();
          if (dist <= match_m) pairs.push_back({dist, i, j});
        }
      }
      std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.d < y.d; });
      std::vector<bool> used_found(found.size()), used_ref(ref.size());
      for (const Pair& p : pairs) {
        if (used_found[p.i] || used_ref[p.j]) continue;
        used_found[p.i] = used_ref[p.j] = true;
        ++s.matched;
        matched_errors.push_back(NearestPole(poses[k] * found[p.i]));
      }
      for (const Eigen::Vector2d& f : found) {
        const double e = NearestPole(poses[k] * f);
        if (e <= match_m) {
          ++s.on_pole;
          on_pole_errors.push_back(e);
        }
      }
    }
    s.recall = s.references ? static_cast<double>(s.matched) / s.references : 0;
    s.precision_flags = s.detections ? static_cast<double>(s.matched) / s.detections : 0;
    s.precision_poles = s.detections ? static_cast<double>(s.on_pole) / s.detections : 0;
    s.median_pole_error_m = Median(matched_errors);
    s.median_on_pole_error_m = Median(on_pole_errors);
    return s;
  }
};

Points ToPoints(const msgs::PoleDetections& d) {
  Points out;
  for (const msgs::PoleDetection& p : d.detections) out.push_back(Polar(p.range_m, p.bearing_rad));
  return out;
}

void PrintRow(const Score& s) {
  std::printf("%-40s %6lld %6lld %7.3f %9.3f %9.3f %10.3f %10.3f\n", s.name.c_str(), static_cast<long long>(s.detections),
              static_cast<long long>(s.matched), s.recall, s.precision_flags, s.precision_poles, s.median_pole_error_m,
              s.median_on_pole_error_m);
}

int Main(int argc, char** argv) {
  fs::path dir = fs::path(SWS_SOURCE_DIR) / ".." / "shared" / "datasets" / "acfr_car_park";
  double match_m = 0.3;
  bool sweep = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--data" && i + 1 < argc) {
      dir = argv[++i];
    } else if (arg == "--match-m" && i + 1 < argc) {
      match_m = std::stod(argv[++i]);
    } else if (arg == "--sweep") {
      sweep = true;
    } else if (arg == "--help" || arg == "-h") {
      std::printf("usage: car_park_benchmark [--data DIR] [--match-m M] [--sweep]\n");
      return 0;
    } else {
      std::fprintf(stderr, "error: unknown argument '%s' (see --help)\n", arg.c_str());
      return 2;
    }
  }
  if (!fs::is_directory(dir / "text")) {
    std::printf("SKIP car_park_benchmark: the ACFR Car Park set is not at %s (give --data DIR)\n", dir.string().c_str());
    return 0;
  }
  const CarParkData data = io::import::ReadCarPark(dir);
  Bench bench{data, {}, LaserPoses(data), match_m};
  for (const msgs::LaserScan& s : data.scans) bench.reference.push_back(FlaggedRuns(s));

  // The reference itself: flagged runs placed with the GPS poses, distance to the nearest pole.
  std::vector<double> ref_errors;
  int64_t ref_count = 0, ref_scans = 0;
  for (size_t k = 0; k < data.scans.size(); ++k) {
    ref_count += static_cast<int64_t>(bench.reference[k].size());
    ref_scans += bench.reference[k].empty() ? 0 : 1;
    for (const Eigen::Vector2d& p : bench.reference[k]) ref_errors.push_back(bench.NearestPole(bench.poses[k] * p));
  }
  std::printf("ACFR Car Park: %zu scans, %lld flagged runs in %lld scans, %zu surveyed poles; flagged runs lie a median "
              "%.3f m from the nearest surveyed pole (pose from GPS + odometry heading); match radius %.2f m\n",
              data.scans.size(), static_cast<long long>(ref_count), static_cast<long long>(ref_scans), data.poles.size(),
              Median(ref_errors), match_m);

  const std::vector<Rigid2d> odometry = OdometryLaserPoses(data);
  using perception::ScanPoleConfirmer;
  using perception::ScanPoleConfirmerConfig;
  using perception::ScanPoleDetector;
  using perception::ScanPoleDetectorConfig;
  auto single = [&](const std::string& name, const ScanPoleDetectorConfig& c) {
    const ScanPoleDetector det(c);
    return bench.Run(name, [&](const msgs::LaserScan& s) { return ToPoints(det.Detect(s)); });
  };
  auto confirmed = [&](const std::string& name, const ScanPoleConfirmerConfig& c) {
    ScanPoleConfirmer confirmer(c);
    return bench.RunSequence(name, [&](size_t k, const msgs::LaserScan& s) { return ToPoints(confirmer.Update(s, odometry[k])); });
  };
  std::vector<Score> scores;
  if (sweep) {
    // One grid around the CarPark presets; each row changes the named parameters.
    std::printf("%-40s %6s %6s %7s %9s %9s %10s %10s\n", "variant", "found", "match", "recall", "prec_flag", "prec_pole",
                "err_match", "err_pole");
    for (double jump : {0.2, 0.3, 0.5}) {
      for (double width : {0.2, 0.3}) {
        PrintRow(bench.Run(fmt::format("range_jump_j{}_w{}", jump, width),
                           [&](const msgs::LaserScan& s) { return RangeJump(s, jump, width); }));
      }
    }
    for (double step : {0.2, 0.3}) {
      for (double max_range : {16.0, 30.0}) {  // 30 m: the reference code's window
        for (double footprint_deg : {0.8, 1.0, 1.2}) {
          for (double slack : {-0.5, 0.0, 0.5, 1.0, 1.5, 2.0}) {
            ScanPoleDetectorConfig c = ScanPoleDetectorConfig::CarPark();
            c.max_range_step_m = step;
            c.edge_jump_m = step;
            c.max_range_m = max_range;
            c.beam_footprint_rad = footprint_deg * std::numbers::pi / 180;
            c.expected_points_slack = slack;
            const std::string name = fmt::format("j{}_r{}_f{}_s{}", step, max_range, footprint_deg, slack);
            PrintRow(single(name, c));
            for (int history : {3, 5, 10}) {
              for (double weak_slack : {slack + 1.0, slack + 1.5, slack + 2.0, 100.0}) {
                ScanPoleConfirmerConfig cc;
                cc.detector = c;
                cc.history_scans = history;
                cc.weak_points_slack = weak_slack;
                PrintRow(confirmed(name + fmt::format("_confirm{}_w{}", history, weak_slack), cc));
              }
            }
          }
        }
      }
    }
    return 0;
  }
  scores.push_back(bench.Run("range_jump_loose", [](const msgs::LaserScan& s) { return RangeJump(s, 0.3, 0.3); }));
  scores.push_back(single("scan_pole_paper_defaults", {}));
  scores.push_back(single("scan_pole_car_park", ScanPoleDetectorConfig::CarPark()));
  scores.push_back(single("scan_pole_car_park_strict", ScanPoleDetectorConfig::CarParkStrict()));
  scores.push_back(confirmed("scan_pole_car_park_confirmed", ScanPoleConfirmerConfig::CarPark()));
  scores.push_back(confirmed("scan_pole_car_park_strict_confirmed", ScanPoleConfirmerConfig::CarParkStrict()));

  std::printf("%-40s %6s %6s %7s %9s %9s %10s %10s\n", "detector", "found", "match", "recall", "prec_flag", "prec_pole",
              "err_match", "err_pole");
  for (const Score& s : scores) PrintRow(s);
  for (const Score& s : scores) std::printf("%s\n", s.Json().dump().c_str());
  return 0;
}

}  // namespace
}  // namespace sws

int main(int argc, char** argv) {
  try {
    return sws::Main(argc, argv);
  } catch (const sws::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
