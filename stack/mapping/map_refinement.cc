#include "stack/mapping/map_refinement.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "stack/common/angle.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::mapping {

std::vector<Anchor> TagAnchors(const std::vector<Anchor>& anchors, const LandmarkMap& v1, const MapRefinementConfig& config) {
  // Candidate offsets per anchor.
  std::vector<std::vector<std::pair<int, Eigen::Vector2d>>> candidates(anchors.size());
  for (size_t i = 0; i < anchors.size(); ++i) {
    if (anchors[i].landmark_id >= 0) continue;
    for (const Landmark& l : v1) {
      if (l.signature_m < config.anchor_min_signature_m || l.height_m < config.anchor_min_height_m) continue;
      const Eigen::Vector2d offset = anchors[i].position_m - l.position_m;
      if (offset.norm() <= config.anchor_search_radius_m) candidates[i].push_back({l.id, offset});
    }
  }
  std::vector<Anchor> out;
  for (size_t i = 0; i < anchors.size(); ++i) {
    Anchor a = anchors[i];
    if (a.landmark_id < 0) {
      double best_score = -1.0, best_distance = 1e300;
      for (const auto& [id, offset] : candidates[i]) {
        double score = 0.0;
        for (size_t j = 0; j < anchors.size(); ++j) {
          if (j == i) continue;
          const double weight = std::exp(-(anchors[j].position_m - a.position_m).norm() / config.anchor_neighbour_scale_m);
          for (const auto& [other_id, other_offset] : candidates[j]) {
            if ((other_offset - offset).norm() < config.anchor_offset_agreement_m) {
              score += weight;
              break;
            }
          }
        }
        // Ties (no neighbour agrees with any candidate) go to the nearest landmark.
        if (score > best_score + 1e-12 || (std::abs(score - best_score) <= 1e-12 && offset.norm() < best_distance)) {
          best_score = score;
          best_distance = offset.norm();
          a.landmark_id = id;
        }
      }
      if (a.landmark_id < 0) continue;
    }
    out.push_back(a);
  }
  return out;
}

namespace {

Rigid2d Planar(const Rigid3d& t) { return Rigid2d(t.translation().head<2>(), t.Yaw()); }

}  // namespace

io::Json MapRefinementResult::StatsJson() const {
  return {{"rear_scans", scans},
          {"detections", detections},
          {"ground_rejected", ground_rejected},
          {"moving_rejected", moving_rejected},
          {"discarded", outcomes.discarded},
          {"updated", outcomes.updated},
          {"moved_from_v1", outcomes.moved_from_prior},
          {"anchored", outcomes.anchored},
          {"anchors_tagged", anchors_tagged},
          {"refined", refined},
          {"unrefined", unrefined}};
}

std::vector<RearScan> DetectRearPoles(const io::Recording& log, const TrikeGeometry& geometry, const PoseTrack& track,
                                      const MapRefinementConfig& config, const TrikeStreams& streams,
                                      RearDetectionStats* stats) {
  const Rigid3d& base_from_sensor_3d = geometry.BaseFromSensor(streams.lidar_rear);
  const std::vector<PoseSample>& samples = track.samples();
  const perception::ScanPoleDetector detector(config.detector);
  std::deque<std::pair<Time, Eigen::Vector2d>> recent;  // detections of the last static_max_age_s
  std::vector<RearScan> out;
  for (const msgs::LaserScan& scan : log.Read<msgs::LaserScan>(streams.lidar_rear)) {
    if (!track.Covers(scan.stamp)) continue;
    ++stats->scans;
    RearScan& kept = out.emplace_back();
    kept.stamp = scan.stamp;
    while (!recent.empty() && (scan.stamp - recent.front().first).seconds() > config.static_max_age_s) recent.pop_front();
    const PoseSample now = track.At(scan.stamp);
    const Rigid3d map_from_sensor_3d = now.MapFromBase() * base_from_sensor_3d;
    for (const msgs::PoleDetection& d : detector.Detect(scan).detections) {
      if (d.range_m > config.max_range_m) continue;
      // Height above the path the trike drove over: the nearest of its poses in the last 30 s.
      const Eigen::Vector3d at = map_from_sensor_3d * Eigen::Vector3d(d.range_m * std::cos(d.bearing_rad),
                                                                      d.range_m * std::sin(d.bearing_rad), 0.0);
      double best = 1e300, path_z = now.state(2);
      for (auto it = std::upper_bound(samples.begin(), samples.end(), scan.stamp,
                                      [](Time t, const PoseSample& p) { return t < p.stamp; });
           it != samples.begin();) {
        --it;
        if ((scan.stamp - it->stamp).seconds() > 30.0) break;
        const double dxy = (it->state.head<2>() - at.head<2>()).squaredNorm();
        if (dxy < best) {
          best = dxy;
          path_z = it->state(2);
        }
      }
      if (at.z() - path_z < config.min_height_above_path_m) {
        ++stats->ground_rejected;
        continue;
      }
      recent.push_back({scan.stamp, at.head<2>()});
      bool seen_before = false;
      for (const auto& [t, xy] : recent) {
        const double age = (scan.stamp - t).seconds();
        if (age >= config.static_min_age_s && age <= config.static_max_age_s &&
            (xy - at.head<2>()).norm() < config.static_radius_m) {
          seen_before = true;
          break;
        }
      }
      if (!seen_before) {
        ++stats->moving_rejected;
        continue;
      }
      Observation z;
      z.range_m = d.range_m;
      z.bearing_rad = d.bearing_rad;
      z.signature_m = std::max(0.0, d.radius_m);
      kept.detections.push_back(z);
      ++stats->detections;
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> PlaceRearDetections(const std::vector<RearScan>& scans, const PoseTrack& track,
                                                 const Rigid3d& base_from_sensor) {
  const Rigid2d base_from_sensor_2d = Planar(base_from_sensor);
  std::vector<Eigen::Vector2d> out;
  for (const RearScan& scan : scans) {
    const Rigid2d map_from_sensor = track.At(scan.stamp).MapFromBase2d() * base_from_sensor_2d;
    for (const Observation& z : scan.detections)
      out.push_back(map_from_sensor * Eigen::Vector2d(z.range_m * std::cos(z.bearing_rad), z.range_m * std::sin(z.bearing_rad)));
  }
  return out;
}

MapRefinementResult RefineMap(const io::Recording& log, const TrikeGeometry& geometry, const PoseTrack& v1_track,
                              const LandmarkMap& v1, const std::vector<Anchor>& anchors,
                              const MapRefinementConfig& config, const TrikeStreams& streams, bool trace) {
  MapRefinementResult r;
  r.anchors = static_cast<int>(anchors.size());
  const std::vector<Anchor> tagged = TagAnchors(anchors, v1, config);
  r.anchors_tagged = static_cast<int>(tagged.size());

  RearDetectionStats detection_stats;
  const std::vector<RearScan> scans = DetectRearPoles(log, geometry, v1_track, config, streams, &detection_stats);
  r.scans = detection_stats.scans;
  r.detections = detection_stats.detections;
  r.ground_rejected = detection_stats.ground_rejected;
  r.moving_rejected = detection_stats.moving_rejected;
  if (trace) r.detections_on_v1 = PlaceRearDetections(scans, v1_track, geometry.BaseFromSensor(streams.lidar_rear));

  const PoseSample& first = v1_track.samples().front();
  EkfSlam slam(first.MapFromBase2d(), first.Covariance2d(), config.slam);
  slam.SetPriorMap(v1, tagged);
  const Rigid2d base_from_sensor = Planar(geometry.BaseFromSensor(streams.lidar_rear));

  std::optional<msgs::WheelTicks> last_ticks;
  double dl_sum = 0.0, da_sum = 0.0;
  Rigid2d increment;  // since the last Predict, in the body frame at the last Predict
  const std::vector<msgs::WheelTicks> ticks = log.Read<msgs::WheelTicks>(streams.wheel_ticks);
  size_t next_tick = 0;
  for (const RearScan& scan : scans) {
    // Odometry up to this scan (ticks at the same stamp first, as the merged log order had them).
    for (; next_tick < ticks.size() && ticks[next_tick].stamp <= scan.stamp; ++next_tick) {
      const msgs::WheelTicks& t = ticks[next_tick];
      if (!v1_track.Covers(t.stamp)) continue;
      if (last_ticks) {
        const WheelStep step = EncoderStep(*last_ticks, t, geometry);
        const double dl = step.distance_m, da = step.turn_rad;
        // Arc: move along the mean heading of the step.
        increment = increment * Rigid2d(dl * std::cos(da / 2), dl * std::sin(da / 2), da);
        dl_sum += std::abs(dl);
        da_sum += std::abs(da);
      }
      last_ticks = t;
    }
    // Predict to this scan with the odometry since the last one.
    const double sl = config.linear_sigma_per_m * dl_sum;
    const double sa = config.angular_sigma_per_m * dl_sum + config.angular_sigma_per_rad * da_sum;
    Eigen::Matrix3d q = Eigen::Vector3d(sl * sl + 1e-10, sl * sl * 0.1 + 1e-10, sa * sa + 1e-12).asDiagonal();
    slam.Predict(increment, q);
    increment = Rigid2d();
    dl_sum = da_sum = 0.0;

    const std::vector<Observation>& observations = scan.detections;
    if (config.track_prior_frame) {
      // v1 was built on the v1 trajectory: where the filter's pose sits relative to it now is
      // where v1's local error sits.
      slam.SetPriorFrame(slam.Pose() * v1_track.At(scan.stamp).MapFromBase2d().inverse());
    }
    if (!observations.empty()) {
      const EkfSlamUpdateStats s = slam.Update(observations, base_from_sensor);
      r.outcomes.discarded += s.discarded;
      r.outcomes.updated += s.updated;
      r.outcomes.moved_from_prior += s.moved_from_prior;
      r.outcomes.anchored += s.anchored;
      r.outcomes.candidate += s.candidate;
      r.outcomes.added += s.added;
    }
    r.trajectory.push_back({scan.stamp, slam.Pose()});
  }

  r.v2 = slam.Landmarks();
  r.refined = static_cast<int>(r.v2.size());
  r.anchors_used = r.outcomes.anchored;
  if (config.keep_unrefined) {
    // Offsets v2 - v1 of the refined landmarks, to move the unrefined ones with their neighbours.
    std::map<int, Eigen::Vector2d> v1_by_id;
    for (const Landmark& l : v1) v1_by_id[l.id] = l.position_m;
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> offsets;  // v1 position, offset
    for (const Landmark& l : r.v2) {
      const auto it = v1_by_id.find(l.id);
      if (it != v1_by_id.end()) offsets.push_back({it->second, l.position_m - it->second});
    }
    for (Landmark l : slam.RemainingPriorMap()) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      double weight = 0.0;
      for (const auto& [at, offset] : offsets) {
        const double d = (at - l.position_m).norm();
        if (d > config.unrefined_offset_radius_m) continue;
        const double w = 1.0 / (1.0 + d);
        sum += w * offset;
        weight += w;
      }
      if (weight > 0) l.position_m += sum / weight;
      r.v2.push_back(l);
      ++r.unrefined;
    }
  }
  std::sort(r.v2.begin(), r.v2.end(), [](const Landmark& a, const Landmark& b) { return a.id < b.id; });
  return r;
}

}  // namespace sws::mapping
