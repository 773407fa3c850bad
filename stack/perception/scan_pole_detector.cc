#include "stack/perception/scan_pole_detector.h"

#include <Eigen/Dense>
#include <cmath>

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
  // Measured on the ACFR Car Park (bench/car_park_benchmark.cc, docs/datasets.md). The SICK's
  // beam footprint makes a 6 cm pole cover two to six beams (median 3, 13 cm wide); isolated
  // single returns are mostly noise; a straight-segment check hurts there (1 cm range steps make
  // short pole clusters look straight), so it is off.
  ScanPoleDetectorConfig c;
  c.max_neighbour_distance_m = 0.20;
  c.skip_no_returns = false;  // a no-return beside a thin pole is its background
  c.min_range_m = 1.0;
  c.max_range_m = 30.0;
  c.min_points = 2;
  c.near_range_m = 6.0;
  c.near_min_points = 3;
  c.max_points = 8;
  c.max_extent_m = 0.25;
  c.min_circle_points = 5;
  c.circle.inlier_distance_m = 0.015;
  c.min_inlier_fraction = 0.8;
  c.max_radius_m = 0.15;
  c.require_centre_behind = true;
  c.assumed_radius_m = 0.03;
  c.edge_jump_m = 0.3;
  c.line_min_points = 0;
  return c;
}

ScanPoleDetectorConfig ScanPoleDetectorConfig::CarParkStrict() {
  ScanPoleDetectorConfig c = CarPark();
  c.min_points = 3;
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

std::vector<ScanCluster> ScanPoleDetector::Cluster(const msgs::LaserScan& scan) const {
  std::vector<ScanCluster> out;
  ScanCluster current;
  bool open = false;
  auto close = [&] {
    if (open && static_cast<int>(current.points_m.size()) >= config_.min_points) out.push_back(current);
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
    if (open && (p - current.points_m.back()).norm() > config_.max_neighbour_distance_m) close();
    if (!open) {
      open = true;
      current.first_beam = i;
    }
    current.last_beam = i;
    current.points_m.push_back(p);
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
  for (const ScanCluster& c : Cluster(scan)) {
    const int count = static_cast<int>(c.points_m.size());
    if (config_.max_points > 0 && count > config_.max_points) continue;
    if (config_.near_range_m > 0 && count < config_.near_min_points) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& p : c.points_m) mean += p;
      if (mean.norm() / count < config_.near_range_m) continue;
    }
    const double extent = (c.points_m.back() - c.points_m.front()).norm();
    if (config_.max_extent_m > 0 && extent > config_.max_extent_m) continue;
    if (config_.edge_jump_m > 0 && !EdgesFree(scan, c)) continue;
    if (config_.line_min_points > 0 && count >= config_.line_min_points && extent >= config_.line_min_extent_m &&
        LineRms(c.points_m) <= config_.line_max_rms_m) {
      continue;
    }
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
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& p : c.points_m) mean += p;
      mean /= static_cast<double>(count);
      centre = mean + config_.assumed_radius_m * mean.normalized();
    }
    out.detections.push_back({centre.norm(), std::atan2(centre.y(), centre.x()), radius});
  }
  return out;
}

}  // namespace sws::perception
