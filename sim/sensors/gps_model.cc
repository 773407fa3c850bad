#include "sim/sensors/gps_model.h"

#include <cmath>
#include <limits>

namespace sws::sim {
namespace {

double Step(double x, double sigma, double a, RandomStream& r) { return a * x + sigma * std::sqrt(1 - a * a) * r.Normal(); }

}  // namespace

GpsModel::GpsModel(const robot::GpsSpec& spec, const worlds::World& world, RandomStream random)
    : spec_(spec), world_(world), random_(std::move(random)), period_(Duration::Seconds(1.0 / spec.rate_hz)) {
  // Start the processes in their stationary distributions.
  open_error_ = {random_.Normal(0, spec.open_sky_sigma_m), random_.Normal(0, spec.open_sky_sigma_m)};
  multipath_unit_ = {random_.Normal(), random_.Normal()};
  vertical_error_ = random_.Normal(0, 1.5 * spec.open_sky_sigma_m);
}

std::pair<double, Eigen::Vector2d> GpsModel::NearestFacade(const Eigen::Vector2d& xy) const {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d away = Eigen::Vector2d::Zero();
  for (const worlds::Building& b : world_.buildings) {
    const Eigen::Vector2d nearest = xy.cwiseMax(b.footprint.min()).cwiseMin(b.footprint.max());
    const double d = (xy - nearest).norm();
    if (d < best) {
      best = d;
      away = d > 1e-9 ? Eigen::Vector2d((xy - nearest) / d) : Eigen::Vector2d::Zero();
    }
  }
  return {best, away};
}

double GpsModel::MultipathSigma(const Eigen::Vector2d& xy) const {
  const double facade = std::exp(-NearestFacade(xy).first / spec_.facade_range_m);
  double canopy = 0.0;
  for (const worlds::Pole& p : world_.poles) {
    if (p.crown_radius_m <= 0) continue;
    const double d = (p.position - xy).norm() / p.crown_radius_m;
    if (d < 1.5) canopy = std::max(canopy, std::clamp(1.5 - d, 0.0, 1.0));
  }
  return spec_.facade_sigma_m * facade + spec_.canopy_sigma_m * canopy;
}

std::optional<msgs::GpsFix> GpsModel::Sample(Time now, const Eigen::Vector3d& antenna) {
  if (now < next_) return std::nullopt;
  next_ = next_ + period_;
  const double a = std::exp(-period_.seconds() / spec_.correlation_time_s);
  for (int i = 0; i < 2; ++i) {
    open_error_[i] = Step(open_error_[i], spec_.open_sky_sigma_m, a, random_);
    multipath_unit_[i] = Step(multipath_unit_[i], 1.0, a, random_);
  }
  vertical_error_ = Step(vertical_error_, 1.5 * spec_.open_sky_sigma_m, a, random_);
  const Eigen::Vector2d xy = antenna.head<2>();
  const double m = MultipathSigma(xy);
  const Eigen::Vector2d away = NearestFacade(xy).second;
  // Reflections bias the fix away from the facade by about half the multipath scale.
  const Eigen::Vector2d multipath = m * multipath_unit_ + 0.5 * m * away;
  last_error_ = open_error_ + multipath;
  const Eigen::Vector2d measured = xy + last_error_;

  msgs::GpsFix fix;
  fix.stamp = now;
  const LatLon ll = world_.frame.ToGeographic(measured);
  fix.latitude_deg = ll.latitude_deg;
  fix.longitude_deg = ll.longitude_deg;
  fix.altitude_m = world_.frame.origin().altitude_m + antenna.z() + vertical_error_ + m * 0.5 * multipath_unit_.x();
  const double reported = std::hypot(spec_.reported_sigma_m, spec_.reported_multipath_fraction * m);
  fix.covariance_enu_m2 = Eigen::Vector3d(reported * reported, reported * reported, 4 * reported * reported).asDiagonal();
  return fix;
}

}  // namespace sws::sim
