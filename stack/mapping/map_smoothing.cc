#include "stack/mapping/map_smoothing.h"

#include <algorithm>
#include <cmath>

#include "stack/common/map_frame.h"
#include "stack/mapping/landmark_map_v1.h"
#include "stack/localization/wheel_gyro_odometry.h"
#include "stack/mapping/pose_landmark_graph.h"
#include "stack/msgs/gps_fix.h"
#include "stack/msgs/imu.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::mapping {

namespace {

// Dead reckoning by gyrodometry (the chair's odometry, WheelGyroOdometry: the encoders' heading
// but where a wheel slips, when the gyro's): the 2D pose D(t) in an arbitrary start frame at
// every tick, with the distance travelled and the angle turned so far; D(a)^-1 D(b) is the
// odometry from a to b. A wheel that slips as the trike starts from a crossing turns the
// encoders' heading by 15 mrad in a step, which the smoother's tight heading model would
// spread over everything after it.
class DeadReckoning {
 public:
  DeadReckoning(const io::Recording& log, const TrikeGeometry& geometry, const PoseTrack& track,
                const TrikeStreams& streams, bool use_gyro) {
    localization::WheelGyroOdometryConfig config;
    config.wheel_radius_m = geometry.wheel_radius_m;
    config.track_width_m = geometry.track_width_m;
    config.use_gyro = use_gyro && log.FindStream(streams.imu) != nullptr;
    // The encoders' track is the trike's own (no caster scrub); learnt from a gyro biased by a
    // milliradian per second it would turn every corner by a percent.
    config.track_time_constant_s = 0.0;
    // The trike's distances stay the encoders': its odometry noise model is fitted to them, and
    // projected by the grade world 1's map went from 0.098 to 0.159 m mean error.
    config.grade_time_constant_s = 0.0;
    localization::WheelGyroOdometry odometry(config);
    // The gyro first where both have a reading at one time: a step uses the readings up to its end.
    std::vector<std::string> inputs = {streams.wheel_ticks};
    if (config.use_gyro) inputs.insert(inputs.begin(), streams.imu);
    io::LogCursor cursor = log.Merge(inputs);
    while (std::optional<io::LogRecord> record = cursor.Next()) {
      if (const auto* imu = std::get_if<msgs::Imu>(&record->message)) {
        odometry.AddImu(*imu);
        continue;
      }
      const auto* t = std::get_if<msgs::WheelTicks>(&record->message);
      if (!t) continue;
      const std::optional<localization::OdometryStep> step = odometry.AddTicks(*t);
      if (stamps_.empty()) {
        stamps_.push_back(t->stamp);
        poses_.emplace_back();
        travelled_.push_back(0.0);
        turned_.push_back(0.0);
        continue;
      }
      if (!step || t->stamp <= stamps_.back()) continue;
      const double dt = (step->to - step->from).seconds();
      const double da = step->omega_radps * dt;
      // On a grade the wheels roll further than the trike moves in the plane: project with
      // the estimated pitch (Eq. 1's cos(beta)).
      const double dl = step->v_mps * dt * std::cos(track.At(t->stamp).state(4));
      poses_.push_back(poses_.back() * Rigid2d(dl * std::cos(da / 2), dl * std::sin(da / 2), da));
      travelled_.push_back(travelled_.back() + std::abs(dl));
      turned_.push_back(turned_.back() + std::abs(da));
      stamps_.push_back(t->stamp);
    }
  }
  bool empty() const { return stamps_.size() < 2; }

  // Interpolated between ticks; clamped outside.
  Rigid2d At(Time t) const { return Interpolate(t, [&](size_t i) { return poses_[i]; }); }
  double Travelled(Time t) const { return Interpolate(t, [&](size_t i) { return travelled_[i]; }); }
  double Turned(Time t) const { return Interpolate(t, [&](size_t i) { return turned_[i]; }); }

 private:
  template <class F>
  auto Interpolate(Time t, F value) const -> decltype(value(0)) {
    const auto it = std::upper_bound(stamps_.begin(), stamps_.end(), t);
    if (it == stamps_.begin()) return value(0);
    if (it == stamps_.end()) return value(stamps_.size() - 1);
    const size_t j = static_cast<size_t>(it - stamps_.begin());
    const double f = (t - stamps_[j - 1]).seconds() / (stamps_[j] - stamps_[j - 1]).seconds();
    using V = decltype(value(0));
    if constexpr (std::is_same_v<V, Rigid2d>) {
      const Rigid2d a = value(j - 1), step = a.inverse() * value(j);
      return a * Rigid2d(f * step.translation(), f * step.rotation());
    } else {
      return value(j - 1) + f * (value(j) - value(j - 1));
    }
  }

  std::vector<Time> stamps_;
  std::vector<Rigid2d> poses_;
  std::vector<double> travelled_, turned_;
};

}  // namespace

io::Json MapSmoothingStats::ToJson() const {
  return {{"keyframes", keyframes}, {"gps_fixes", gps_fixes}, {"side_observations", side_observations},
          {"rear_observations", rear_observations}, {"rear_unassociated", rear_unassociated}, {"anchor_priors", anchor_priors},
          {"merged", merged}, {"unconfirmed", unconfirmed}, {"iterations", iterations},
          {"initial_cost", initial_cost}, {"final_cost", final_cost}};
}

MapRefinementResult SmoothMap(const io::Recording& log, const TrikeGeometry& geometry, const PoseTrack& track,
                              const std::vector<LandmarkCandidate>& candidates,
                              const std::vector<std::vector<int>>& members, const LandmarkMap& v1,
                              const std::vector<Anchor>& anchors, const std::vector<RearScan>& rear,
                              const MapSmoothingConfig& config, bool correct_half_view_centroid,
                              const TrikeStreams& streams, MapSmoothingStats* stats) {
  const DeadReckoning odometry(log, geometry, track, streams, config.gyrodometry);

  // Keyframes on a fixed grid over the track; a measurement at t sits on the nearest keyframe k,
  // carried there by the odometry D(t_k)^-1 D(t) (a fraction of a metre: millimetres of error).
  std::vector<Time> keyframes;
  for (Time t = track.start(); t <= track.end(); t = t + Duration::Seconds(config.keyframe_interval_s)) keyframes.push_back(t);
  const auto nearest_keyframe = [&](Time t) {
    const double f = (t - track.start()).seconds() / config.keyframe_interval_s;
    return std::clamp(static_cast<int>(std::lround(f)), 0, static_cast<int>(keyframes.size()) - 1);
  };
  const auto to_keyframe = [&](int k, Time t) { return odometry.At(keyframes[static_cast<size_t>(k)]).inverse() * odometry.At(t); };

  // The measurements, each on its keyframe.
  struct Step {
    Rigid2d relative;
    Eigen::Matrix3d covariance;
  };
  std::vector<Step> steps;
  for (size_t k = 0; k + 1 < keyframes.size(); ++k) {
    const Time a = keyframes[k], b = keyframes[k + 1];
    const double dl = odometry.Travelled(b) - odometry.Travelled(a), da = odometry.Turned(b) - odometry.Turned(a);
    const double sl = config.linear_sigma_per_m * dl, sw = config.lateral_sigma_per_m * dl;
    const double sa = config.angular_sigma_per_m * dl + config.angular_sigma_per_rad * da;
    steps.push_back({odometry.At(a).inverse() * odometry.At(b), Eigen::Vector3d(sl * sl + 1e-8, sw * sw + 1e-8, sa * sa + 1e-10).asDiagonal()});
  }
  struct Fix {
    int keyframe;
    Eigen::Vector2d body_point, map_xy;
    Eigen::Matrix2d covariance;
  };
  std::vector<Fix> fixes;
  const MapFrame frame(geometry.origin);
  const Eigen::Vector2d antenna_xy = geometry.base_from_gps_antenna.head<2>();
  for (const msgs::GpsFix& fix : log.Read<msgs::GpsFix>(streams.gps)) {
    if (!fix.valid || !track.Covers(fix.stamp)) continue;
    const int k = nearest_keyframe(fix.stamp);
    fixes.push_back({k, to_keyframe(k, fix.stamp) * antenna_xy, frame.ToMap({fix.latitude_deg, fix.longitude_deg}),
                     fix.covariance_enu_m2.topLeftCorner<2, 2>() * (config.gps_sigma_scale * config.gps_sigma_scale)});
  }
  struct Sighting {
    int keyframe;
    Eigen::Vector2d body_xy;
    int v1_index;  // side sightings: the v1 landmark they made; rear: -1 (associated per pass)
  };
  std::vector<Sighting> side, back;
  for (size_t j = 0; j < members.size(); ++j) {
    for (int c : members[j]) {
      const LandmarkCandidate& candidate = candidates[static_cast<size_t>(c)];
      const Eigen::Vector2d seen = candidate.pose.MapFromBase2d().inverse() * CandidateCentre(candidate, correct_half_view_centroid);
      const int k = nearest_keyframe(candidate.pose.stamp);
      side.push_back({k, to_keyframe(k, candidate.pose.stamp) * seen, static_cast<int>(j)});
    }
  }
  const Rigid3d& base_from_rear = geometry.BaseFromSensor(streams.lidar_rear);
  int last_keyframe = -1;
  for (const RearScan& scan : rear) {
    if (scan.detections.empty()) continue;
    const int k = nearest_keyframe(scan.stamp);
    // One scan per keyframe: consecutive scans see the same points of the same poles, so their
    // errors are nearly the same; taken as independent they would outweigh the odometry.
    if (config.one_rear_scan_per_keyframe && k == last_keyframe) continue;
    last_keyframe = k;
    // The detection's horizontal offset from base_link, in a frame turned by the yaw only: the
    // scan plane tilts with the trike's pitch and roll (8.5 % grades: 6 cm at the lidar's
    // height, and more along the beam), which a planar projection would get wrong.
    const PoseSample at = track.At(scan.stamp);
    const Eigen::Matrix3d level =
        Eigen::AngleAxisd(-at.state(3), Eigen::Vector3d::UnitZ()).toRotationMatrix() * at.MapFromBase().rotation().toRotationMatrix();
    const Rigid2d keyframe_from_base = to_keyframe(k, scan.stamp);
    for (const Observation& z : scan.detections) {
      const Eigen::Vector3d in_base =
          base_from_rear * Eigen::Vector3d(z.range_m * std::cos(z.bearing_rad), z.range_m * std::sin(z.bearing_rad), 0.0);
      back.push_back({k, keyframe_from_base * (level * in_base).head<2>(), -1});
    }
  }

  // The estimate: poses, and landmarks as groups of v1 landmarks (a pole mapped twice, at both
  // ends of the loop or by both side lidars, becomes one group once the smoothing brings the
  // two together).
  std::vector<Rigid2d> poses;
  for (const Time& t : keyframes) poses.push_back(track.At(t).MapFromBase2d());
  std::vector<int> group(v1.size());
  std::vector<Eigen::Vector2d> position;
  std::vector<double> signature;
  for (size_t j = 0; j < v1.size(); ++j) {
    group[j] = static_cast<int>(j);
    position.push_back(v1[j].position_m);
    signature.push_back(v1[j].signature_m);
  }
  std::vector<int> anchor_group;
  for (const Anchor& a : anchors) anchor_group.push_back(a.landmark_id >= 0 && a.landmark_id < static_cast<int>(v1.size()) ? a.landmark_id : -1);

  const Eigen::Matrix2d side_covariance = Eigen::Matrix2d::Identity() * config.side_sigma_m * config.side_sigma_m;
  const Eigen::Matrix2d rear_covariance = Eigen::Matrix2d::Identity() * config.rear_sigma_m * config.rear_sigma_m;
  std::vector<Eigen::Matrix2d> covariance;
  std::vector<int> rear_support;  // per landmark: rear detections associated with it (this pass)
  std::vector<int> rear_group(back.size(), -1);  // per rear detection: its landmark (this pass), -1: none
  for (int pass = 0; pass < config.association_passes; ++pass) {
    PoseLandmarkGraph graph;
    for (const Rigid2d& p : poses) graph.AddPose(p);
    for (const Eigen::Vector2d& l : position) graph.AddLandmark(l);
    for (size_t k = 0; k < steps.size(); ++k)
      graph.AddOdometry(static_cast<int>(k), static_cast<int>(k + 1), steps[k].relative, steps[k].covariance);
    for (const Fix& f : fixes) graph.AddPositionFix(f.keyframe, f.body_point, f.map_xy, f.covariance);
    for (const Sighting& s : side)
      graph.AddObservation(s.keyframe, group[static_cast<size_t>(s.v1_index)], s.body_xy, side_covariance, config.huber_k);
    // (Re-)associate the rear detections with the landmarks at the current estimate.
    stats->rear_observations = stats->rear_unassociated = 0;
    rear_support.assign(position.size(), 0);
    rear_group.assign(back.size(), -1);
    for (size_t b = 0; pass >= config.rear_from_pass && b < back.size(); ++b) {
      const Sighting& s = back[b];
      const Eigen::Vector2d at = poses[static_cast<size_t>(s.keyframe)] * s.body_xy;
      int best = -1;
      double best_distance = config.association_radius_m;
      for (size_t j = 0; j < position.size(); ++j) {
        const double d = (position[j] - at).norm();
        if (d < best_distance) best_distance = d, best = static_cast<int>(j);
      }
      if (best < 0) {
        ++stats->rear_unassociated;
        continue;
      }
      graph.AddObservation(s.keyframe, best, s.body_xy, rear_covariance, config.huber_k);
      rear_group[b] = best;
      ++stats->rear_observations;
      ++rear_support[static_cast<size_t>(best)];
    }
    stats->anchor_priors = 0;
    for (size_t i = 0; i < anchors.size(); ++i) {
      if (anchor_group[i] < 0) continue;
      graph.AddLandmarkPrior(anchor_group[i], anchors[i].position_m,
                             Eigen::Matrix2d::Identity() * anchors[i].sigma_m * anchors[i].sigma_m, config.anchor_huber_k);
      ++stats->anchor_priors;
    }
    const GraphSolveStats solved = graph.Optimize(config.max_iterations);
    if (pass == 0) stats->initial_cost = solved.initial_cost;
    stats->final_cost = solved.final_cost;
    stats->iterations += solved.iterations;
    for (size_t k = 0; k < poses.size(); ++k) poses[k] = graph.Pose(static_cast<int>(k));
    for (size_t j = 0; j < position.size(); ++j) position[j] = graph.Landmark(static_cast<int>(j));
    if (pass + 1 == config.association_passes) {
      covariance = graph.LandmarkCovariances();
      break;
    }

    // Landmarks now closer than merge_radius_m with similar signatures are one pole.
    std::vector<int> merged_into(position.size(), -1);
    std::vector<Eigen::Vector2d> new_position;
    std::vector<double> new_signature;
    for (size_t a = 0; a < position.size(); ++a) {
      if (merged_into[a] >= 0) continue;
      merged_into[a] = static_cast<int>(new_position.size());
      Eigen::Vector2d sum = position[a];
      double sum_signature = signature[a];
      int n = 1;
      for (size_t b = a + 1; b < position.size(); ++b) {
        if (merged_into[b] >= 0 || (position[b] - position[a]).norm() >= config.merge_radius_m ||
            std::abs(signature[b] - signature[a]) > config.merge_signature_m)
          continue;
        merged_into[b] = merged_into[a];
        sum += position[b];
        sum_signature += signature[b];
        ++n;
        ++stats->merged;
      }
      new_position.push_back(sum / n);
      new_signature.push_back(sum_signature / n);
    }
    for (int& g : group) g = merged_into[static_cast<size_t>(g)];
    position = std::move(new_position);
    signature = std::move(new_signature);
    // Re-tag each anchor to the nearest landmark it can be (a tree or lamp post) at the refined
    // estimate; none beyond anchor_retag_radius_m.
    std::vector<double> height(position.size(), 0.0);
    for (size_t j = 0; j < v1.size(); ++j)
      height[static_cast<size_t>(group[j])] = std::max(height[static_cast<size_t>(group[j])], v1[j].height_m);
    for (size_t i = 0; i < anchors.size(); ++i) {
      int best = -1;
      double best_distance = config.anchor_retag_radius_m;
      for (size_t j = 0; j < position.size(); ++j) {
        const double d = (position[j] - anchors[i].position_m).norm();
        if (signature[j] >= config.anchor_min_signature_m && height[j] >= config.anchor_min_height_m && d < best_distance)
          best_distance = d, best = static_cast<int>(j);
      }
      anchor_group[i] = best;
    }
  }

  // M_v2: a landmark per group, with the id, signature and counts of its v1 members.
  MapRefinementResult r;
  std::vector<int> output_index(position.size(), -1);
  // Side-rear consistency: a landmark that stands taller than the rear lidar's scan plane is
  // seen by it for seconds after the trike passes; one it never saw was not there then (a
  // person walking by, seen once by a side lidar).
  const double rear_height_m = base_from_rear.translation().z();
  std::vector<double> group_height(position.size(), 0.0);
  for (size_t j = 0; j < v1.size(); ++j)
    group_height[static_cast<size_t>(group[j])] = std::max(group_height[static_cast<size_t>(group[j])], v1[j].height_m);
  for (size_t j = 0; j < v1.size(); ++j) {
    const size_t g = static_cast<size_t>(group[j]);
    if (config.require_rear_confirmation && rear_support[g] < config.rear_confirmations &&
        group_height[g] > rear_height_m + config.rear_confirmation_margin_m) {
      if (output_index[g] == -1) ++stats->unconfirmed;
      output_index[g] = -2;
      continue;
    }
    if (output_index[g] == -2) continue;
    if (output_index[g] < 0) {
      output_index[g] = static_cast<int>(r.v2.size());
      Landmark l = v1[j];
      l.position_m = position[g];
      l.covariance_m2 = covariance[g];
      r.v2.push_back(l);
      continue;
    }
    Landmark& l = r.v2[static_cast<size_t>(output_index[g])];
    const double n = l.observations + v1[j].observations;
    l.signature_m = (l.signature_m * l.observations + v1[j].signature_m * v1[j].observations) / std::max(1.0, n);
    l.observations += v1[j].observations;
    l.height_m = std::max(l.height_m, v1[j].height_m);
  }
  for (size_t k = 0; k < keyframes.size(); ++k) r.trajectory.push_back({keyframes[k], poses[k]});
  // The self-check's evidence (map_quality.h), at the refined estimate.
  MapQualityEvidence& evidence = r.quality_evidence;
  const auto since_start = [&](int keyframe) { return (keyframes[static_cast<size_t>(keyframe)] - keyframes.front()).seconds(); };
  for (size_t i = 0; i < anchors.size(); ++i) {
    MapQualityEvidence::AnchorResidual a{anchors[i].name, anchors[i].position_m, anchors[i].sigma_m, anchor_group[i] >= 0, 0.0};
    if (a.tagged) a.residual_m = (position[static_cast<size_t>(anchor_group[i])] - anchors[i].position_m).norm();
    evidence.anchors.push_back(a);
  }
  std::vector<MapQualityEvidence::RefinedLandmark> seen(position.size());
  std::vector<bool> sighted(position.size(), false);
  for (const Sighting& s : side) {
    const size_t g = static_cast<size_t>(group[static_cast<size_t>(s.v1_index)]);
    evidence.sighting_residuals_m.push_back((poses[static_cast<size_t>(s.keyframe)] * s.body_xy - position[g]).norm());
    const double t = since_start(s.keyframe);
    seen[g].first_seen_s = sighted[g] ? std::min(seen[g].first_seen_s, t) : t;
    seen[g].last_seen_s = sighted[g] ? std::max(seen[g].last_seen_s, t) : t;
    sighted[g] = true;
  }
  for (size_t b = 0; b < back.size(); ++b) {
    if (rear_group[b] < 0) continue;
    MapQualityEvidence::RefinedLandmark& l = seen[static_cast<size_t>(rear_group[b])];
    const double t = since_start(back[b].keyframe);
    if (l.first_rear_s < 0 || t < l.first_rear_s) l.first_rear_s = t;
  }
  for (size_t g = 0; g < position.size(); ++g) {
    if (output_index[g] < 0) continue;  // not in M_v2
    const Landmark& l = r.v2[static_cast<size_t>(output_index[g])];
    seen[g].position_m = l.position_m;
    seen[g].signature_m = l.signature_m;
    seen[g].height_m = l.height_m;
    evidence.landmarks.push_back(seen[g]);
  }
  for (size_t k = 0; k < poses.size(); ++k) evidence.poses.push_back({since_start(static_cast<int>(k)), poses[k]});
  stats->keyframes = static_cast<int>(keyframes.size());
  stats->gps_fixes = static_cast<int>(fixes.size());
  stats->side_observations = static_cast<int>(side.size());
  r.refined = static_cast<int>(r.v2.size());
  r.anchors = static_cast<int>(anchors.size());
  r.anchors_tagged = r.anchors_used = stats->anchor_priors;
  return r;
}

}  // namespace sws::mapping
