#include "sim/render/world_views.h"

#include <gtest/gtest.h>

#include "stack/common/error.h"
#include "worlds/world_generator.h"

namespace sws::sim {
namespace {

worlds::World Tiny() { return worlds::LoadAndGenerateWorld(worlds::WorldSpecPath("tiny")); }

// Pixels within 0.06 of an RGB colour.
int CountColor(const Image& image, std::array<float, 3> rgb) {
  int n = 0;
  for (int i = 0; i < image.width * image.height; ++i) {
    bool match = true;
    for (int c = 0; c < 3; ++c) match = match && std::abs(image.rgb[3 * i + c] / 255.0 - rgb[c]) < 0.06;
    n += match;
  }
  return n;
}

}  // namespace

TEST(WorldViews, TopViewShowsEveryPoleTypeTheRouteAndDestinations) {
  const Image image = RenderWorldView(Tiny(), {.view = "top", .width = 800, .height = 600});
  ASSERT_EQ(image.width, 800);
  // Marker colours of the map (world_views.cc): each pole type, and the destinations.
  EXPECT_GT(CountColor(image, {0.10f, 0.75f, 0.15f}), 20) << "street trees";
  EXPECT_GT(CountColor(image, {0.15f, 0.45f, 1.00f}), 20) << "parking meters";
  EXPECT_GT(CountColor(image, {0.85f, 0.15f, 0.85f}), 20) << "lamp posts";
  EXPECT_GT(CountColor(image, {1.00f, 0.60f, 0.05f}), 20) << "street signs";
  EXPECT_GT(CountColor(image, {1.00f, 0.90f, 0.10f}), 20) << "destinations";
}

TEST(WorldViews, StreetViewShowsSkyAboveAndGroundBelow) {
  const Image image = RenderWorldView(Tiny(), {.view = "street", .width = 320, .height = 240});
  // Sky pixels (clearly blue) fill part of the top third and none of the bottom third.
  auto sky_fraction = [&](int row0, int row1) {
    int n = 0;
    for (int r = row0; r < row1; ++r) {
      for (int c = 0; c < image.width; ++c) {
        const uint8_t* p = image.Pixel(c, r);
        n += p[2] > p[0] + 40 && p[2] > 150;
      }
    }
    return static_cast<double>(n) / ((row1 - row0) * image.width);
  };
  EXPECT_GT(sky_fraction(0, 80), 0.1);
  EXPECT_LT(sky_fraction(160, 240), 0.01);
}

TEST(WorldViews, BadOptionsAreInputErrors) {
  const worlds::World w = Tiny();
  EXPECT_THROW(RenderWorldView(w, {.view = "side"}), InputError);
  EXPECT_THROW(RenderWorldView(w, {.view = "street", .street_loop_fraction = 1.5}), InputError);
  EXPECT_THROW(RenderWorldView(w, {.view = "top", .frame = "planet"}), InputError);
}

}  // namespace sws::sim
