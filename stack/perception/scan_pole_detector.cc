#include "stack/perception/scan_pole_detector.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "stack/common/error.h"

namespace sws::perception {

namespace {

Eigen::Vector2d Point(const msgs::LaserScan& scan, int beam) {
  const double r = scan.ranges_m[static_cast<size_t>(beam)];
  const double a = scan.BeamAngle(static_cast<size_t>(beam));
  return {r * std::cos(a), r * std::sin(a)};
}

// Rms distance of the points from their best-fit line (principal axis).
double LineRms(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  return std::sqrt(std::max(0.0, eig.eigenvalues()(0)) / static_cast<double>(points.size()));
}

}  // namespace

ScanPoleDetectorConfig ScanPoleDetectorConfig::CarPark() {
  // From the sensor and the poles (docs/datasets.md, "Car Park pole-detection benchmark"): the
  // poles are 6 cm thick (R = 3 cm); the SICK's footprint widens every object by about 1 deg
  // (measured: a pole covers 2 atan(R / r) + 1.0 deg of beams from 5 to 15 m); a pole may drop
  // one beam of its expected count (slack 1). Range jumps of 20 cm (twice the 10 cm neighbour
  // distance of the paper) split clusters, and the pole must stand as much in front of both
  // neighbours. 16 m: the tape flags the benchmark scores against end there.
  ScanPoleDetectorConfig c;
  c.max_neighbour_distance_m = 0.5;  // the lateral beam step is 14 cm at 16 m: the range step decides
  c.max_range_step_m = 0.2;
  c.skip_no_returns = false;  // a no-return beside a thin pole is its background
  c.min_range_m = 1.0;
  c.max_range_m = 30.0;
  c.min_points = 2;
  c.max_extent_m = 0.3;
  c.pole_radius_m = 0.03;
  c.beam_footprint_rad = 1.0 * std::numbers::pi / 180;
  c.expected_points_slack = 1.0;
  // No circle fit: a 6 cm pole's few points (their spread is the footprint, not the pole's arc)
  // give no usable circle; fitting the clusters of 5 or more points lost 8 % of the poles.
  c.min_circle_points = 1000;
  // The centre: the nearest return along the mean bearing, not pushed back by the 3 cm radius
  // (the surveyed positions agree best with the face; docs/datasets.md).
  c.centre_from_nearest = true;
  c.assumed_radius_m = 0.0;
  c.edge_jump_m = 0.2;
  c.line_min_points = 0;
  return c;
}

ScanPoleDetectorConfig ScanPoleDetectorConfig::CarParkStrict() {
  ScanPoleDetectorConfig c = CarPark();
  c.expected_points_slack = 0.0;
  return c;
}

ScanPoleConfirmerConfig ScanPoleConfirmerConfig::CarPark() {
  ScanPoleConfirmerConfig c;
  c.detector = ScanPoleDetectorConfig::CarPark();
  c.weak_points_slack = 100.0;
  return c;
}

ScanPoleConfirmerConfig ScanPoleConfirmerConfig::CarParkStrict() {
  ScanPoleConfirmerConfig c;
  c.detector = ScanPoleDetectorConfig::CarParkStrict();
  c.weak_points_slack = 2.0;
  return c;
}

ScanPoleDetector::ScanPoleDetector(const ScanPoleDetectorConfig& config) : config_(config) {
  SWS_CHECK(config_.min_points >= 1, "min_points must be at least 1");
  SWS_CHECK(config_.min_circle_points >= 3, "min_circle_points must be at least 3");
}

bool ScanPoleDetector::InRange(const msgs::LaserScan& scan, int beam) const {
  const float r = scan.ranges_m[static_cast<size_t>(beam)];
  return std::isfinite(r) && r >= config_.min_range_m && r <= config_.max_range_m;
}

double ScanPoleDetector::ExpectedPoints(double range_m, double angle_increment_rad) const {
  if (config_.pole_radius_m <= 0 || range_m <= 0 || angle_increment_rad <= 0) return 0.0;
  return (2 * std::atan(config_.pole_radius_m / range_m) + config_.beam_footprint_rad) / angle_increment_rad;
}

std::vector<ScanCluster> ScanPoleDetector::Cluster(const msgs::LaserScan& scan) const {
  return Cluster(scan, config_.min_points);
}

std::vector<ScanCluster> ScanPoleDetector::Cluster(const msgs::LaserScan& scan, int min_points) const {
  std::vector<ScanCluster> out;
  ScanCluster current;
  bool open = false;
  int last = -1;
  auto close = [&] {
    if (open && static_cast<int>(current.points_m.size()) >= min_points) out.push_back(current);
    open = false;
    current = ScanCluster();
  };
  const int n = static_cast<int>(scan.size());
  for (int i = 0; i < n; ++i) {
    if (!InRange(scan, i)) {
      if (!config_.skip_no_returns) close();
      continue;
    }
    const Eigen::Vector2d p = Point(scan, i);
    if (open && ((p - current.points_m.back()).norm() > config_.max_neighbour_distance_m ||
                 (config_.max_range_step_m > 0 &&
                  std::abs(scan.ranges_m[static_cast<size_t>(i)] - scan.ranges_m[static_cast<size_t>(last)]) >
                      config_.max_range_step_m))) {
      close();
    }
    if (!open) {
      open = true;
      current.first_beam = i;
    }
    current.last_beam = i;
    current.points_m.push_back(p);
    last = i;
  }
  close();
  return out;
}

bool ScanPoleDetector::EdgesFree(const msgs::LaserScan& scan, const ScanCluster& c) const {
  const int n = static_cast<int>(scan.size());
  auto free_beside = [&](int beam, int edge) {
    if (beam < 0 || beam >= n) return false;  // the scan's own edge: the cluster may go on
    const float r = scan.ranges_m[static_cast<size_t>(beam)];
    if (!std::isfinite(r)) return true;
    return r >= scan.ranges_m[static_cast<size_t>(edge)] + config_.edge_jump_m;
  };
  return free_beside(c.first_beam - 1, c.first_beam) && free_beside(c.last_beam + 1, c.last_beam);
}

msgs::PoleDetections ScanPoleDetector::Detect(const msgs::LaserScan& scan) const {
  msgs::PoleDetections out;
  out.stamp = scan.stamp;
  out.frame_id = scan.frame_id;
  for (const ScanPoleCandidate& c : Candidates(scan, config_.min_points)) {
    if (c.strong) out.detections.push_back(c.detection);
  }
  return out;
}

std::vector<ScanPoleCandidate> ScanPoleDetector::Candidates(const msgs::LaserScan& scan, int min_candidate_points) const {
  std::vector<ScanPoleCandidate> out;
  for (const ScanCluster& c : Cluster(scan, std::max(1, min_candidate_points))) {
    const int count = static_cast<int>(c.points_m.size());
    if (config_.max_points > 0 && count > config_.max_points) continue;
    const double extent = (c.points_m.back() - c.points_m.front()).norm();
    if (config_.max_extent_m > 0 && extent > config_.max_extent_m) continue;
    if (config_.edge_jump_m > 0 && !EdgesFree(scan, c)) continue;
    if (config_.line_min_points > 0 && count >= config_.line_min_points && extent >= config_.line_min_extent_m &&
        LineRms(c.points_m) <= config_.line_max_rms_m) {
      continue;
    }
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : c.points_m) mean += p;
    mean /= static_cast<double>(count);
    Eigen::Vector2d centre;
    double radius = -1.0;
    if (count >= config_.min_circle_points) {
      const std::optional<Circle> fit = FitCircle(c.points_m, config_.circle);
      if (!fit || fit->inlier_fraction < config_.min_inlier_fraction || fit->radius_m > config_.max_radius_m ||
          fit->radius_m < config_.min_radius_m) {
        continue;
      }
      if (config_.require_centre_behind) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& p : c.points_m) nearest = std::min(nearest, p.norm());
        if (fit->centre_m.norm() <= nearest) continue;
      }
      centre = fit->centre_m;
      radius = fit->radius_m;
    } else {
      Eigen::Vector2d front = mean;
      if (config_.centre_from_nearest) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& p : c.points_m) nearest = std::min(nearest, p.norm());
        front = nearest * mean.normalized();
      }
      centre = front + config_.assumed_radius_m * front.normalized();
    }
    ScanPoleCandidate candidate;
    candidate.detection = {centre.norm(), std::atan2(centre.y(), centre.x()), radius};
    candidate.points = count;
    candidate.expected_points = ExpectedPoints(mean.norm(), scan.angle_increment_rad);
    candidate.strong = count >= config_.min_points &&
                       !(config_.near_range_m > 0 && count < config_.near_min_points && mean.norm() < config_.near_range_m) &&
                       !(config_.pole_radius_m > 0 && count < candidate.expected_points - config_.expected_points_slack);
    out.push_back(candidate);
  }
  return out;
}

ScanPoleConfirmer::ScanPoleConfirmer(const ScanPoleConfirmerConfig& config) : config_(config), detector_(config.detector) {
  SWS_CHECK(config_.weak_min_points >= 1, "weak_min_points must be at least 1");
  SWS_CHECK(config_.history_scans >= 0, "history_scans must not be negative");
}

msgs::PoleDetections ScanPoleConfirmer::Update(const msgs::LaserScan& scan, const Rigid2d& odom_from_sensor) {
  msgs::PoleDetections out;
  out.stamp = scan.stamp;
  out.frame_id = scan.frame_id;
  std::vector<Eigen::Vector2d> strong;
  const int min_points = std::min(config_.weak_min_points, config_.detector.min_points);
  for (const ScanPoleCandidate& c : detector_.Candidates(scan, min_points)) {
    const Eigen::Vector2d odom =
        odom_from_sensor * (c.detection.range_m * Eigen::Vector2d(std::cos(c.detection.bearing_rad), std::sin(c.detection.bearing_rad)));
    bool take = c.strong;
    if (c.strong) {
      strong.push_back(odom);
    } else if (c.points >= config_.weak_min_points &&
               !(c.expected_points > 0 && c.points < c.expected_points - config_.weak_points_slack)) {
      for (const std::vector<Eigen::Vector2d>& past : history_) {
        for (const Eigen::Vector2d& p : past) take = take || (p - odom).norm() <= config_.confirm_radius_m;
      }
    }
    if (take) out.detections.push_back(c.detection);
  }
  history_.push_back(std::move(strong));
  while (static_cast<int>(history_.size()) > config_.history_scans) history_.pop_front();
  return out;
}

}  // namespace sws::perception
