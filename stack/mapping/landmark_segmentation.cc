#include "stack/mapping/landmark_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "stack/common/angle.h"
#include "stack/msgs/laser_scan.h"

namespace sws::mapping {

void SegmentationStats::Add(const SegmentationStats& o) {
  scans += o.scans;
  windows += o.windows;
  points += o.points;
  clusters += o.clusters;
  for (const auto& [k, v] : o.verdicts) verdicts[k] += v;
  edge_rejected += o.edge_rejected;
  wall_rejected += o.wall_rejected;
  duplicates += o.duplicates;
  register_s += o.register_s;
  ground_s += o.ground_s;
  cluster_s += o.cluster_s;
  gates_s += o.gates_s;
}

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// One scan registered in the map frame.
struct RegisteredScan {
  Time stamp;
  perception::Points3 points;
  std::vector<float> horizontal_range_m;  // of each point from the lidar
};

RegisteredScan Register(const msgs::LaserScan& scan, const PoseTrack& track, const Rigid3d& base_from_sensor,
                        double max_range_m) {
  RegisteredScan out;
  out.stamp = scan.stamp;
  const size_t n = scan.size();
  if (n == 0) return out;
  const PoseSample a = track.At(scan.BeamTime(0));
  const PoseSample b = track.At(scan.BeamTime(n - 1));
  const double dyaw = WrapAngle(b.state(3) - a.state(3));
  out.points.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const float r = scan.ranges_m[i];
    if (!std::isfinite(r) || r < scan.range_min_m) continue;
    const double angle = scan.BeamAngle(i);
    const Eigen::Vector3d in_base = base_from_sensor * Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 0.0);
    const Eigen::Vector2d from_sensor = in_base.head<2>() - base_from_sensor.translation().head<2>();
    const double horizontal = from_sensor.norm();
    if (horizontal > max_range_m) continue;
    out.horizontal_range_m.push_back(static_cast<float>(horizontal));
    // The pose at this beam's time, between the poses at the first and last beam.
    const double f = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    PoseSample p = a;
    p.state = a.state + f * (b.state - a.state);
    p.state(3) = a.state(3) + f * dyaw;
    out.points.push_back((p.MapFromBase() * in_base).cast<float>());
  }
  return out;
}

struct WindowCluster {
  perception::Cluster indices;
  Eigen::Vector2d centroid_xy;
  int first_scan = 0, last_scan = 0;  // within the window
};

}  // namespace

std::vector<LandmarkCandidate> SegmentLandmarks(const io::LogReader& log, const std::string& stream,
                                                const PoseTrack& track, const TrikeGeometry& geometry,
                                                const LandmarkSegmentationConfig& config, SegmentationStats& stats) {
  const Rigid3d& base_from_sensor = geometry.BaseFromSensor(stream);
  const int n = config.window_scans, step = std::max(1, config.window_scans / 2);
  std::deque<RegisteredScan> scans;  // the current window's scans
  std::vector<LandmarkCandidate> candidates;
  int window_index = 0;

  auto process_window = [&]() {
    ++stats.windows;
    // Gather the window's points with the index of the scan each came from.
    perception::Points3 points, near;
    std::vector<int> scan_of;
    for (size_t s = 0; s < scans.size(); ++s) {
      points.insert(points.end(), scans[s].points.begin(), scans[s].points.end());
      scan_of.insert(scan_of.end(), scans[s].points.size(), static_cast<int>(s));
      for (size_t i = 0; i < scans[s].points.size(); ++i)
        if (scans[s].horizontal_range_m[i] <= config.ground_fit_range_m) near.push_back(scans[s].points[i]);
    }
    auto t0 = Clock::now();
    // Ground removal keeps the scan index beside each surviving point.
    const std::optional<perception::GroundPlane> plane = perception::FitGroundPlane(near, config.ground);
    perception::Points3 above;
    std::vector<int> above_scan;
    above.reserve(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      if (perception::AboveGround(plane, points[i], config.ground)) {
        above.push_back(points[i]);
        above_scan.push_back(scan_of[i]);
      }
    }
    stats.ground_s += Since(t0);
    t0 = Clock::now();
    const std::vector<perception::Cluster> raw = config.voxel_clustering
                                                     ? perception::EuclideanClustersVoxel(above, config.clustering)
                                                     : perception::EuclideanClustersPcl(above, config.clustering);
    // Merge clusters whose xy centroids are within merge_radius_m (a lamp post split by a band of
    // dropouts is one pole).
    std::vector<WindowCluster> clusters;
    for (const perception::Cluster& c : raw) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (int i : c) sum += above[i].head<2>().cast<double>();
      const Eigen::Vector2d centroid = sum / static_cast<double>(c.size());
      WindowCluster* into = nullptr;
      for (WindowCluster& w : clusters)
        if ((w.centroid_xy - centroid).norm() < config.merge_radius_m) into = &w;
      if (!into) {
        clusters.push_back({c, centroid, 0, 0});
      } else {
        const double wa = static_cast<double>(into->indices.size()), wb = static_cast<double>(c.size());
        into->centroid_xy = (into->centroid_xy * wa + centroid * wb) / (wa + wb);
        into->indices.insert(into->indices.end(), c.begin(), c.end());
      }
    }
    stats.cluster_s += Since(t0);
    t0 = Clock::now();
    stats.clusters += static_cast<int>(clusters.size());
    // Walls: clusters at least wall_min_extent_m long over the ground and wall_min_height_m tall
    // (facades, seen through glass between the mullions that occlude them in pieces).
    std::vector<const WindowCluster*> walls;
    for (const WindowCluster& w : clusters) {
      Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
      for (int i : w.indices) {
        lo = lo.cwiseMin(above[i]);
        hi = hi.cwiseMax(above[i]);
      }
      if ((hi - lo).head<2>().norm() >= config.wall_min_extent_m && hi.z() - lo.z() >= config.wall_min_height_m) walls.push_back(&w);
    }
    // Whether a wall has a point within wall_clearance_m of xy (a mullion in front of its glass).
    const auto against_wall = [&](const WindowCluster& self, const Eigen::Vector2d& xy) {
      const float r2 = static_cast<float>(config.wall_clearance_m * config.wall_clearance_m);
      for (const WindowCluster* w : walls) {
        if (w == &self) continue;
        for (int i : w->indices)
          if ((above[i].head<2>() - xy.cast<float>()).squaredNorm() < r2) return true;
      }
      return false;
    };
    const int last_scan = static_cast<int>(scans.size()) - 1;
    for (WindowCluster& w : clusters) {
      std::sort(w.indices.begin(), w.indices.end());
      w.first_scan = last_scan;
      w.last_scan = 0;
      for (int i : w.indices) {
        w.first_scan = std::min(w.first_scan, above_scan[i]);
        w.last_scan = std::max(w.last_scan, above_scan[i]);
      }
      // The scan in the middle of the cluster fixes the pose it was seen from.
      const int mid_scan = (w.first_scan + w.last_scan) / 2;
      const PoseSample pose = track.At(scans[static_cast<size_t>(mid_scan)].stamp);
      const Eigen::Vector2d sensor_xy = (pose.MapFromBase() * base_from_sensor.translation()).head<2>();
      const perception::ClusterShape shape = perception::DescribeCluster(above, w.indices, sensor_xy);
      const perception::GateVerdict verdict = perception::CheckPoleGates(shape, config.gates);
      const bool at_edge = w.first_scan < config.edge_scans || w.last_scan > last_scan - config.edge_scans;
      const bool at_wall = config.reject_at_wall && verdict == perception::GateVerdict::kPole && !at_edge &&
                           against_wall(w, shape.centroid.head<2>());
      if (stats.trace && shape.height_m > 0.3)
        stats.trace->push_back({shape.centroid, stream, window_index,
                                at_edge && config.reject_window_edges ? "window_edge"
                                : at_wall                             ? "at_wall"
                                                                      : std::string(perception::GateVerdictName(verdict)),
                                shape});
      if (config.reject_window_edges && at_edge) {
        if (verdict == perception::GateVerdict::kPole) ++stats.edge_rejected;
        continue;
      }
      if (at_wall) {
        ++stats.wall_rejected;
        continue;
      }
      ++stats.verdicts[std::string(perception::GateVerdictName(verdict))];
      if (verdict != perception::GateVerdict::kPole) continue;
      LandmarkCandidate c;
      c.centroid_m = shape.centroid;
      c.signature_m = shape.signature_m;
      c.shape = shape;
      c.pose = pose;
      c.sensor_xy = sensor_xy;
      c.sensor = stream;
      c.window = window_index;
      // A candidate already found in the previous, overlapping window is the same landmark:
      // keep the view with more points.
      bool duplicate = false;
      for (auto it = candidates.rbegin(); it != candidates.rend() && it->window >= window_index - 1; ++it) {
        if ((it->centroid_m.head<2>() - c.centroid_m.head<2>()).norm() < config.duplicate_radius_m) {
          if (c.shape.points > it->shape.points) *it = c;
          duplicate = true;
          break;
        }
      }
      if (duplicate) {
        ++stats.duplicates;
      } else {
        candidates.push_back(c);
      }
    }
    stats.gates_s += Since(t0);
    ++window_index;
  };

  io::LogCursor cursor = log.Iterate(stream);
  int since_window = 0;
  bool full_once = false;
  while (std::optional<io::LogRecord> r = cursor.Next()) {
    const auto* scan = std::get_if<msgs::LaserScan>(&r->message);
    if (!scan) continue;
    ++stats.scans;
    if (!track.Covers(scan->stamp)) continue;  // before the first GPS fix or after the last tick
    const auto t0 = Clock::now();
    scans.push_back(Register(*scan, track, base_from_sensor, config.max_horizontal_range_m));
    stats.points += static_cast<int64_t>(scans.back().points.size());
    stats.register_s += Since(t0);
    if (static_cast<int>(scans.size()) > n) scans.pop_front();
    ++since_window;
    if (static_cast<int>(scans.size()) == n && (!full_once || since_window >= step)) {
      process_window();
      full_once = true;
      since_window = 0;
    }
  }
  if (!scans.empty() && (!full_once || since_window > 0)) process_window();  // the tail
  return candidates;
}

}  // namespace sws::mapping
