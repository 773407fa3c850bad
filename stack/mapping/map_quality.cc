#include "stack/mapping/map_quality.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stack/common/rounding.h"
#include "stack/common/statistics.h"

namespace sws::mapping {

MapQuality AssessMapQuality(const MapQualityEvidence& e, const MapQualityConfig& config) {
  MapQuality q;
  q.assessed = true;
  const auto warn = [&](std::string message) {
    q.trusted = false;
    q.warnings.push_back(std::move(message));
  };

  // Anchors: each against its landmark, or an untagged one against the nearest it could tag.
  q.anchors = static_cast<int>(e.anchors.size());
  double sum_squares = 0.0, information = 0.0;
  int measured = 0;
  for (const MapQualityEvidence::AnchorResidual& a : e.anchors) {
    double residual = a.residual_m;
    if (a.tagged) {
      ++q.anchors_tagged;
      information += 1.0 / std::max(a.sigma_m * a.sigma_m, 1e-12);
    } else {
      residual = -1.0;
      for (const MapQualityEvidence::RefinedLandmark& l : e.landmarks) {
        const double d = (l.position_m - a.position_m).norm();
        if (l.signature_m >= config.anchor_min_signature_m && l.height_m >= config.anchor_min_height_m &&
            d <= config.anchor_search_radius_m && (residual < 0 || d < residual))
          residual = d;
      }
      if (residual < 0) continue;  // its pole was not mapped: nothing to judge
    }
    const double sigmas = residual / std::max(a.sigma_m, 1e-6);
    sum_squares += sigmas * sigmas;
    ++measured;
    if (residual > q.anchor_max_residual_m) q.anchor_max_residual_m = residual, q.worst_anchor = a.name;
    if (sigmas > config.anchor_max_sigmas)
      warn(fmt::format("anchor '{}' is {:.2f} m from {} landmark ({:.1f} sigma): clicked on another pole, or the map is bent "
                       "away from it",
                       a.name, residual, a.tagged ? "its" : "the nearest", sigmas));
  }
  if (measured > 0) q.anchor_rms_sigmas = std::sqrt(sum_squares / (2.0 * measured));  // per axis
  if (information > 0) q.registration_sigma_m = 1.0 / std::sqrt(information);
  if (q.anchor_rms_sigmas > config.anchor_max_rms_sigmas)
    warn(fmt::format("the anchors are {:.1f} sigma from their landmarks (RMS per axis; at most {:.1f}): the map does not fit them",
                     q.anchor_rms_sigmas, config.anchor_max_rms_sigmas));

  // Repeated sightings.
  if (!e.sighting_residuals_m.empty()) {
    q.sighting_rms_m = RootMeanSquare(e.sighting_residuals_m);
    q.sighting_p95_m = Quantile(e.sighting_residuals_m, 0.95);
    if (q.sighting_p95_m > config.sighting_max_p95_m)
      warn(fmt::format("the side lidars' sightings of a pole lie up to {:.2f} m from it (95th percentile; at most {:.2f}): the "
                       "poses disagree between passes",
                       q.sighting_p95_m, config.sighting_max_p95_m));
  }

  // The lap's closure: the poles mapped at the end of a loop behind its start are seen again at
  // the start.
  if (e.poses.size() >= 2 && (e.poses.back().second.translation() - e.poses.front().second.translation()).norm() <= config.closure_radius_m) {
    const double duration_s = e.poses.back().first;
    const auto behind_the_start = [&](const Eigen::Vector2d& xy) {
      for (const auto& [t, pose] : e.poses) {
        if (t > config.closure_start_window_s) break;
        const Eigen::Vector2d in_base = pose.inverse() * xy;
        if (in_base.norm() <= config.closure_range_m && in_base.x() < 0 &&
            std::abs(std::atan2(in_base.y(), -in_base.x())) <= config.closure_half_angle_rad)
          return true;
      }
      return false;
    };
    for (const MapQualityEvidence::RefinedLandmark& l : e.landmarks) {
      if (l.last_seen_s < duration_s - config.closure_end_window_s || l.signature_m < config.closure_min_signature_m ||
          l.height_m < config.closure_min_height_m || !behind_the_start(l.position_m))
        continue;
      ++q.closure_poles;
      q.closure_seen += l.first_seen_s <= config.closure_start_window_s ||
                        (l.first_rear_s >= 0 && l.first_rear_s <= config.closure_start_window_s);
    }
    q.closure_checked = q.closure_poles >= config.closure_min_poles;
    if (q.closure_checked && q.closure_seen < config.closure_min_share * q.closure_poles)
      warn(fmt::format("the lap does not close: of the {} poles mapped at its end that stand behind its start, {} are seen "
                       "again in its first {:.0f} s (at least {:.0f} %): the start and the end of the drive disagree",
                       q.closure_poles, q.closure_seen, config.closure_start_window_s, 100 * config.closure_min_share));
  }
  return q;
}

io::Json MapQuality::ToJson() const {
  if (!assessed) return {{"assessed", false}};
  io::Json j = {{"assessed", true},
                {"trusted", trusted},
                {"warnings", warnings},
                {"anchors", anchors},
                {"anchors_tagged", anchors_tagged},
                {"anchor_rms_sigmas", RoundTo(anchor_rms_sigmas, 1e-3)},
                {"anchor_max_residual_m", RoundTo(anchor_max_residual_m, 1e-3)},
                {"worst_anchor", worst_anchor},
                {"registration_sigma_m", RoundTo(registration_sigma_m, 1e-4)},
                {"sighting_rms_m", RoundTo(sighting_rms_m, 1e-4)},
                {"sighting_p95_m", RoundTo(sighting_p95_m, 1e-4)},
                {"closure_checked", closure_checked}};
  if (closure_checked) j["closure_poles"] = closure_poles, j["closure_seen"] = closure_seen;
  return j;
}

}  // namespace sws::mapping
