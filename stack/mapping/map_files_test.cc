// Landmark map files: what LandmarkMapGeoJson writes reads back, to its rounding, and a
// malformed feature is an error naming it.
#include "stack/mapping/map_files.h"

#include <gtest/gtest.h>

#include "stack/common/error.h"

namespace sws::mapping {
namespace {

TEST(LandmarkMapGeoJson, ReadsBackWhatItWrote) {
  Landmark a;
  a.id = 7;
  a.position_m = {12.345678, -3.210987};
  a.covariance_m2 << 0.0041234, 0.0003456, 0.0003456, 0.0052344;
  a.signature_m = 0.123456;
  a.signature_sigma_m = 0.031234;
  a.observations = 12;
  a.height_m = 2.3456;
  const MapFrame frame(GeoOrigin{40.607, -75.378, 110.0});
  const LandmarkMapFile read = ParseLandmarkMapGeoJson(LandmarkMapGeoJson(frame, {a}, "landmark_map_v2", {"lehigh_loop", 4}), "test");
  ASSERT_EQ(read.landmarks.size(), 1u);
  const Landmark& b = read.landmarks[0];
  EXPECT_EQ(b.id, 7);
  EXPECT_NEAR(b.position_m.x(), a.position_m.x(), 0.5e-4);
  EXPECT_NEAR(b.position_m.y(), a.position_m.y(), 0.5e-4);
  EXPECT_NEAR((b.covariance_m2 - a.covariance_m2).cwiseAbs().maxCoeff(), 0.0, 0.5e-6);
  EXPECT_NEAR(b.signature_m, a.signature_m, 0.5e-4);
  EXPECT_NEAR(b.signature_sigma_m, a.signature_sigma_m, 0.5e-4);
  EXPECT_EQ(b.observations, 12);
  EXPECT_NEAR(b.height_m, a.height_m, 0.5e-3);
  EXPECT_EQ(read.identity.world, "lehigh_loop");
  EXPECT_EQ(read.identity.world_seed, 4u);
  EXPECT_NEAR(read.origin.latitude_deg, 40.607, 1e-9);
}

TEST(LandmarkMapGeoJson, AFeatureWithoutAPositionIsAnErrorNamingIt) {
  io::Json j = LandmarkMapGeoJson(MapFrame(GeoOrigin{40.607, -75.378, 110.0}), {Landmark{}, Landmark{}}, "landmark_map_v2");
  j["features"][1]["properties"].erase("y_m");
  try {
    ParseLandmarkMapGeoJson(j, "map.geojson");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("map.geojson: features[1]: properties.y_m missing"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sws::mapping
