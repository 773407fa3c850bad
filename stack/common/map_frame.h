// The map frame: a local metric ENU frame aligned with UTM, its origin at a geographic anchor.
// map (x, y) = UTM (easting, northing) - UTM(origin), always in the origin's UTM zone.
#pragma once

#include <Eigen/Core>
#include <string>

namespace sws {

struct GeoOrigin {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;

  template <class Archive>
  void Visit(Archive& a) {
    a.Required("latitude_deg", latitude_deg, {-80.0, 84.0});  // UTM's domain
    a.Required("longitude_deg", longitude_deg, {-180.0, 180.0});
    a("altitude_m", altitude_m, {-500.0, 9000.0});
  }
};

struct LatLon {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
};

class MapFrame {
 public:
  explicit MapFrame(const GeoOrigin& origin);

  Eigen::Vector2d ToMap(const LatLon& p) const;
  LatLon ToGeographic(const Eigen::Vector2d& map_xy) const;

  const GeoOrigin& origin() const { return origin_; }
  int utm_zone() const { return zone_; }
  bool north() const { return north_; }
  double origin_easting_m() const { return easting_; }
  double origin_northing_m() const { return northing_; }
  // EPSG code of the UTM zone ("EPSG:32618" for zone 18 north).
  std::string EpsgCode() const;

 private:
  GeoOrigin origin_;
  int zone_ = 0;
  bool north_ = true;
  double easting_ = 0.0;
  double northing_ = 0.0;
};

}  // namespace sws
