#include "stack/common/map_frame.h"

#include <GeographicLib/UTMUPS.hpp>
#include <fmt/format.h>

namespace sws {

MapFrame::MapFrame(const GeoOrigin& origin) : origin_(origin) {
  GeographicLib::UTMUPS::Forward(origin.latitude_deg, origin.longitude_deg, zone_, north_, easting_,
                                 northing_);
}

Eigen::Vector2d MapFrame::ToMap(const LatLon& p) const {
  int zone;
  bool north;
  double e, n;
  GeographicLib::UTMUPS::Forward(p.latitude_deg, p.longitude_deg, zone, north, e, n, zone_);
  // Points across the equator from the origin stay in the origin's hemisphere convention.
  if (north != north_) n += north_ ? -GeographicLib::UTMUPS::UTMShift() : GeographicLib::UTMUPS::UTMShift();
  return {e - easting_, n - northing_};
}

LatLon MapFrame::ToGeographic(const Eigen::Vector2d& map_xy) const {
  LatLon out;
  GeographicLib::UTMUPS::Reverse(zone_, north_, easting_ + map_xy.x(), northing_ + map_xy.y(),
                                 out.latitude_deg, out.longitude_deg);
  return out;
}

std::string MapFrame::EpsgCode() const { return fmt::format("EPSG:{}", (north_ ? 32600 : 32700) + zone_); }

}  // namespace sws
