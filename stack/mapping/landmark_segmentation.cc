#include "stack/mapping/landmark_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <optional>

#include "stack/common/angle.h"
#include "stack/msgs/laser_scan.h"

namespace sws::mapping {

io::Json SegmentationStats::ToJson() const {
  return {{"scans", scans},          {"slow_scans", slow_scans}, {"windows", windows},
          {"points", points},        {"clusters", clusters},
          {"verdicts", verdicts},    {"edge_rejected", edge_rejected},
          {"wall_rejected", wall_rejected}, {"stems", stems},
          {"duplicates", duplicates}};
}

void SegmentationStats::Add(const SegmentationStats& o) {
  scans += o.scans;
  windows += o.windows;
  points += o.points;
  clusters += o.clusters;
  for (const auto& [k, v] : o.verdicts) verdicts[k] += v;
  edge_rejected += o.edge_rejected;
  wall_rejected += o.wall_rejected;
  duplicates += o.duplicates;
  stems += o.stems;
  slow_scans += o.slow_scans;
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
};

std::vector<perception::Cluster> Clusters(const perception::Points3& points, const LandmarkSegmentationConfig& config) {
  return config.voxel_clustering ? perception::EuclideanClustersVoxel(points, config.clustering)
                                 : perception::EuclideanClustersPcl(points, config.clustering);
}

}  // namespace

bool AddsCoverage(const Eigen::Vector3d& sensor, const Eigen::Vector3d& last_kept, double heading_rad,
                  const LandmarkSegmentationConfig& config) {
  const Eigen::Vector3d moved = sensor - last_kept;
  if (moved.norm() < config.min_scan_spacing_m) return false;
  return !config.skip_scans_behind || Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad)).dot(moved.head<2>()) > 0.0;
}

perception::Cluster PostBelowTop(const perception::Points3& points, const perception::Cluster& cluster,
                                 const perception::GroundPlane& plane, const LandmarkSegmentationConfig& config) {
  perception::Cluster post;
  for (int i : cluster)
    if (plane.HeightOf(points[i]) <= config.post_top_m) post.push_back(i);
  return post;
}

std::vector<perception::Cluster> PoleColumns(const perception::Points3& points, const perception::Cluster& cluster,
                                             const perception::GroundPlane& plane,
                                             const LandmarkSegmentationConfig& config, const Eigen::Vector2d& viewpoint_xy) {
  perception::Points3 band;
  for (int i : cluster)
    if (plane.HeightOf(points[i]) >= config.stem_band_bottom_m) band.push_back(points[i]);
  if (static_cast<int>(band.size()) < config.gates.min_points) return {};
  struct Stem {
    Eigen::Vector2f axis;
    float radius;
  };
  // Width of the part's points within stem_taper_band_m of its bottom (top = false) or top.
  const auto end_width = [&](const perception::Cluster& part, double bottom, double top, bool at_top) {
    perception::Cluster end;
    for (int i : part)
      if (at_top ? band[i].z() >= top - config.stem_taper_band_m : band[i].z() <= bottom + config.stem_taper_band_m)
        end.push_back(i);
    return perception::DescribeCluster(band, end, viewpoint_xy).width_m;
  };
  std::vector<Stem> stems;
  for (const perception::Cluster& part : Clusters(band, config)) {
    const perception::ClusterShape shape = perception::DescribeCluster(band, part, viewpoint_xy);
    const perception::GateVerdict v = perception::CheckPoleGates(shape, config.gates);
    if (v == perception::GateVerdict::kTooFewPoints || v == perception::GateVerdict::kTooShort) continue;
    if (v != perception::GateVerdict::kPole) return {};
    // A pole keeps its width to the top of the band; a person's head is half their shoulders.
    const double top = shape.bottom_z_m + shape.height_m;
    if (end_width(part, shape.bottom_z_m, top, true) < config.stem_min_taper * end_width(part, shape.bottom_z_m, top, false))
      continue;
    Eigen::Vector2f axis = Eigen::Vector2f::Zero();
    for (int i : part) axis += band[i].head<2>();
    axis /= static_cast<float>(part.size());
    float radius = 0;
    for (int i : part) radius = std::max(radius, (band[i].head<2>() - axis).norm());
    stems.push_back({axis, radius + static_cast<float>(config.stem_column_margin_m)});
  }
  std::vector<perception::Cluster> columns;
  for (const Stem& s : stems) {
    perception::Cluster column;
    for (int i : cluster)
      if ((points[i].head<2>() - s.axis).norm() <= s.radius) column.push_back(i);
    columns.push_back(std::move(column));
  }
  return columns;
}

std::vector<LandmarkCandidate> SegmentLandmarks(const io::Recording& log, const std::string& stream,
                                                const PoseTrack& track, const TrikeGeometry& geometry,
                                                const LandmarkSegmentationConfig& config, SegmentationStats& stats) {
  const Rigid3d& base_from_sensor = geometry.BaseFromSensor(stream);
  const int n = config.window_scans, step = std::max(1, config.window_scans / 2);
  std::deque<RegisteredScan> scans;  // the current window's scans
  std::vector<LandmarkCandidate> candidates;
  std::vector<std::pair<int, Eigen::Vector2d>> at_wall_seen;  // window, centroid of each pole rejected at a wall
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
    const std::vector<perception::Cluster> raw = Clusters(above, config);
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
        clusters.push_back({c, centroid});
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
    std::vector<const WindowCluster*> walls, short_walls;
    for (const WindowCluster& w : clusters) {
      Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
      for (int i : w.indices) {
        lo = lo.cwiseMin(above[i]);
        hi = hi.cwiseMax(above[i]);
      }
      const double extent = (hi - lo).head<2>().norm();
      if (hi.z() - lo.z() < config.wall_min_height_m) continue;
      if (extent >= config.wall_min_extent_m) walls.push_back(&w);
      if (extent >= config.thin_pole_wall_min_extent_m) short_walls.push_back(&w);
    }
    // Whether a wall other than `exclude` has a point within wall_clearance_m of xy (a mullion in
    // front of its glass).
    const auto against_wall = [&](const WindowCluster* exclude, const Eigen::Vector2d& xy, bool thin) {
      const float r2 = static_cast<float>(config.wall_clearance_m * config.wall_clearance_m);
      for (const WindowCluster* w : thin ? short_walls : walls) {
        if (w == exclude) continue;
        for (int i : w->indices)
          if ((above[i].head<2>() - xy.cast<float>()).squaredNorm() < r2) return true;
      }
      return false;
    };
    const int last_scan = static_cast<int>(scans.size()) - 1;
    // Gates, window edge and wall for the points `indices` (ascending) of cluster `parent`; an
    // accepted pole becomes a candidate. Returns the gate verdict.
    const auto evaluate = [&](const WindowCluster& parent, const perception::Cluster& indices, bool stem) {
      int first = last_scan, last = 0;
      for (int i : indices) {
        first = std::min(first, above_scan[i]);
        last = std::max(last, above_scan[i]);
      }
      // The scan in the middle of the cluster fixes the pose it was seen from.
      const PoseSample pose = track.At(scans[static_cast<size_t>((first + last) / 2)].stamp);
      const Eigen::Vector2d sensor_xy = (pose.MapFromBase() * base_from_sensor.translation()).head<2>();
      const perception::ClusterShape shape = perception::DescribeCluster(above, indices, sensor_xy);
      const perception::GateVerdict verdict = perception::CheckPoleGates(shape, config.gates);
      const bool at_edge = first < config.edge_scans || last > last_scan - config.edge_scans;
      const bool at_wall = config.reject_at_wall && verdict == perception::GateVerdict::kPole && !at_edge &&
                           against_wall(&parent, shape.centroid.head<2>(), shape.signature_m <= config.wall_neighbour_max_signature_m);
      const bool at_edge_rejected = config.reject_window_edges && at_edge;
      if (stats.trace && shape.height_m > 0.3 && (!stem || verdict == perception::GateVerdict::kPole))
        stats.trace->push_back({shape.centroid, pose, stream, window_index,
                                at_edge_rejected ? "window_edge"
                                : at_wall        ? "at_wall"
                                : stem           ? "stem"
                                                 : std::string(perception::GateVerdictName(verdict)),
                                std::string(perception::GateVerdictName(verdict)), shape});
      if (at_edge_rejected) {
        if (verdict == perception::GateVerdict::kPole) ++stats.edge_rejected;
        return verdict;
      }
      if (at_wall) {
        ++stats.wall_rejected;
        at_wall_seen.push_back({window_index, shape.centroid.head<2>()});
        return verdict;
      }
      if (!stem) ++stats.verdicts[std::string(perception::GateVerdictName(verdict))];
      if (verdict != perception::GateVerdict::kPole) return verdict;
      if (stem) ++stats.stems;
      LandmarkCandidate c;
      c.centroid_m = shape.centroid;
      c.signature_m = shape.signature_m;
      c.shape = shape;
      c.pose = pose;
      c.sensor_xy = sensor_xy;
      c.sensor = stream;
      c.window = c.first_window = c.last_window = window_index;
      // A candidate already found in the previous, overlapping window is the same landmark:
      // keep the view with more points.
      for (auto it = candidates.rbegin(); it != candidates.rend() && it->window >= window_index - 1; ++it) {
        if ((it->centroid_m.head<2>() - c.centroid_m.head<2>()).norm() < config.duplicate_radius_m) {
          c.first_window = it->first_window;
          if (c.shape.points > it->shape.points) *it = c;
          it->last_window = window_index;
          ++stats.duplicates;
          return verdict;
        }
      }
      candidates.push_back(c);
      return verdict;
    };
    // Stems are searched from the lidar at the window's middle scan.
    const Eigen::Vector2d viewpoint = (track.At(scans[scans.size() / 2].stamp).MapFromBase() * base_from_sensor.translation()).head<2>();
    for (WindowCluster& w : clusters) {
      std::sort(w.indices.begin(), w.indices.end());
      const perception::GateVerdict verdict = evaluate(w, w.indices, false);
      if (verdict == perception::GateVerdict::kPole || !plane) continue;
      if (config.recover_posts && verdict == perception::GateVerdict::kNotRound &&
          evaluate(w, PostBelowTop(above, w.indices, *plane, config), true) == perception::GateVerdict::kPole)
        continue;
      if (!config.recover_stems) continue;
      for (const perception::Cluster& column : PoleColumns(above, w.indices, *plane, config, viewpoint))
        evaluate(w, column, true);
    }
    stats.gates_s += Since(t0);
    ++window_index;
  };

  io::LogCursor cursor = log.Iterate(stream);
  int since_window = 0;
  bool full_once = false;
  std::optional<Eigen::Vector3d> last_sensor;
  while (std::optional<io::LogRecord> r = cursor.Next()) {
    const auto* scan = std::get_if<msgs::LaserScan>(&r->message);
    if (!scan) continue;
    ++stats.scans;
    if (!track.Covers(scan->stamp)) continue;  // before the first GPS fix or after the last tick
    const PoseSample at = track.At(scan->stamp);
    const Eigen::Vector3d sensor = at.MapFromBase() * base_from_sensor.translation();
    if (last_sensor && !AddsCoverage(sensor, *last_sensor, at.state(3), config)) {
      ++stats.slow_scans;
      continue;
    }
    last_sensor = sensor;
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
  // A thin pole that an overlapping window found against a wall stands at that wall: the facade
  // behind a glass front is seen in pieces between its mullions, and a window that sees only
  // short pieces took the mullion for a street pole. (A tree by a facade is thicker.) And a pole
  // found against a wall in as many windows as free of one is at that wall (wall_vote_max_signature_m).
  if (config.reject_at_wall) {
    const double r = config.duplicate_radius_m;
    std::vector<bool> at_wall(candidates.size(), false);
    for (size_t k = 0; k < candidates.size(); ++k) {
      const LandmarkCandidate& c = candidates[k];
      if (c.signature_m > std::max(config.wall_neighbour_max_signature_m, config.wall_vote_max_signature_m)) continue;
      int walls = 0, free = 0;
      for (const auto& [window, xy] : at_wall_seen) {
        if ((xy - c.centroid_m.head<2>()).norm() >= r) continue;
        ++walls;
        if (std::abs(window - c.window) <= 1 && c.signature_m <= config.wall_neighbour_max_signature_m) at_wall[k] = true;
      }
      for (const LandmarkCandidate& o : candidates) free += (o.centroid_m.head<2>() - c.centroid_m.head<2>()).norm() < r;
      if (c.signature_m <= config.wall_vote_max_signature_m && walls > 0 && walls >= free) at_wall[k] = true;
    }
    std::vector<LandmarkCandidate> kept;
    for (size_t k = 0; k < candidates.size(); ++k) {
      if (at_wall[k]) ++stats.wall_rejected;
      else kept.push_back(std::move(candidates[k]));
    }
    candidates = std::move(kept);
  }
  return candidates;
}

}  // namespace sws::mapping
