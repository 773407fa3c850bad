#include "stack/io/geojson.h"

#include <gtest/gtest.h>

namespace sws::io {

TEST(GeoJson, PointsAreLonLatAndCarryTheMapFrame) {
  const MapFrame frame(GeoOrigin{40.607, -75.378, 120.0});
  const Json p = GeoJsonPoint(frame, {0, 0}, {{"id", 7}});
  EXPECT_EQ(p["geometry"]["type"], "Point");
  EXPECT_NEAR(p["geometry"]["coordinates"][0].get<double>(), -75.378, 1e-8);  // longitude first
  EXPECT_NEAR(p["geometry"]["coordinates"][1].get<double>(), 40.607, 1e-8);
  const Json c = GeoJsonCollection(frame, Json::array({p}));
  EXPECT_EQ(c["type"], "FeatureCollection");
  EXPECT_EQ(c["properties"]["map_frame"]["utm_zone"], 18);
  const GeoOrigin o = GeoJsonOrigin(c);
  EXPECT_DOUBLE_EQ(o.latitude_deg, 40.607);
  EXPECT_DOUBLE_EQ(o.altitude_m, 120.0);
}

TEST(GeoJson, PolygonRingsAreClosedAndCounterClockwise) {
  const MapFrame frame(GeoOrigin{40.607, -75.378, 0.0});
  const Json poly = GeoJsonPolygon(frame, {{0, 0}, {0, 10}, {10, 10}, {10, 0}}, Json::object());  // clockwise in
  const Json& ring = poly["geometry"]["coordinates"][0];
  ASSERT_EQ(ring.size(), 5u);
  EXPECT_EQ(ring.front(), ring.back());
  double area2 = 0;
  for (size_t i = 0; i + 1 < ring.size(); ++i) {
    area2 += ring[i][0].get<double>() * ring[i + 1][1].get<double>() - ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  }
  EXPECT_GT(area2, 0);
}

}  // namespace sws::io
