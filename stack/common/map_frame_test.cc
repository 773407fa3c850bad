#include "stack/common/map_frame.h"

#include <gtest/gtest.h>

namespace sws {

TEST(MapFrame, OriginMapsToZeroAndRoundTrips) {
  const MapFrame frame(GeoOrigin{40.607, -75.378, 100.0});
  EXPECT_EQ(frame.utm_zone(), 18);
  EXPECT_TRUE(frame.north());
  EXPECT_EQ(frame.EpsgCode(), "EPSG:32618");
  const Eigen::Vector2d o = frame.ToMap({40.607, -75.378});
  EXPECT_NEAR(o.norm(), 0.0, 1e-6);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(300, -200), Eigen::Vector2d(-1500, 2500)}) {
    const LatLon ll = frame.ToGeographic(p);
    EXPECT_TRUE(frame.ToMap(ll).isApprox(p, 1e-9));
  }
}

TEST(MapFrame, AxesPointEastAndNorth) {
  const MapFrame frame(GeoOrigin{40.607, -75.378, 0.0});
  const LatLon north = frame.ToGeographic({0, 1000});
  const LatLon east = frame.ToGeographic({1000, 0});
  EXPECT_GT(north.latitude_deg, 40.607);
  EXPECT_NEAR(north.latitude_deg - 40.607, 1000 / 111000.0, 1e-4);  // about 111 km per degree
  EXPECT_GT(east.longitude_deg, -75.378);
}

}  // namespace sws
