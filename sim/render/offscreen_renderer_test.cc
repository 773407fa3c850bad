#include "sim/render/offscreen_renderer.h"

#include "sim/model/model_loader.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "stack/common/error.h"

namespace sws::sim {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// Grey ground, a red box (group 2) at (2, 1) and a blue sphere at (-2, -1), both 1 m across.
constexpr char kSceneXml[] = R"(
<mujoco model="render_test">
  <visual>
    <global offwidth="320" offheight="240"/>
    <quality offsamples="0"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.3 0.3 0.3" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light pos="0 0 20" dir="0.3 0.2 -1" directional="true" specular="0.1 0.1 0.1"/>
    <geom name="ground" type="box" size="6 6 0.05" pos="0 0 -0.05" rgba="0.6 0.6 0.6 1"/>
    <geom name="red_box" type="box" size="0.5 0.5 0.5" pos="2 1 0.5" rgba="1 0 0 1" group="2"/>
    <geom name="blue_sphere" type="sphere" size="0.5" pos="-2 -1 0.5" rgba="0 0 1 1"/>
  </worldbody>
</mujoco>
)";

// Compiles MJCF text, failing the test on any MuJoCo warning.
ModelPtr LoadModelFromString(const char* xml) {
  LoadedModel loaded = sws::sim::LoadModelFromString(xml);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  return std::move(loaded.model);
}

// Pictures for a human to look at land in the build tree.
fs::path OutputFolder() {
  const fs::path folder = fs::path(SWS_BINARY_DIR) / "test_output" / "sim_render";
  fs::create_directories(folder);
  return folder;
}

bool RedDominant(const uint8_t* p) { return p[0] > 100 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }
bool BlueDominant(const uint8_t* p) { return p[2] > 100 && p[2] > 2 * p[0] && p[2] > 2 * p[1]; }
bool GreenDominant(const uint8_t* p) { return p[1] > 100 && p[1] > 2 * p[0] && p[1] > 2 * p[2]; }

std::string Rgb(const uint8_t* p) {
  return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
}

class OffscreenRendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModelFromString(kSceneXml);
    ASSERT_NE(model_, nullptr);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    renderer_ = std::make_unique<OffscreenRenderer>(model_.get(), kWidth, kHeight);
  }

  // Top-down, 8 m tall (10.7 m wide) around the origin: +x right, +y up.
  static CameraView TopDown() { return TopDownView(Eigen::Vector3d::Zero(), 8.0); }

  // The pixel of `p` under the top-down view.
  static std::pair<int, int> PixelOf(const CameraView& view, const Eigen::Vector3d& p) {
    const auto px = ProjectToPixel(view, kWidth, kHeight, p);
    EXPECT_TRUE(px.has_value());
    return {static_cast<int>(px->x()), static_cast<int>(px->y())};
  }

  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<OffscreenRenderer> renderer_;
};

TEST_F(OffscreenRendererTest, TopDownShowsRedBoxAndBlueSphereAtTheirProjectedPixels) {
  const CameraView view = TopDown();
  const Image image = renderer_->Render(*data_, view);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgb.size(), static_cast<size_t>(kWidth * kHeight * 3));
  WritePng(image, OutputFolder() / "top_down.png");

  const auto [red_col, red_row] = PixelOf(view, Eigen::Vector3d(2, 1, 1));      // box top centre
  const auto [blue_col, blue_row] = PixelOf(view, Eigen::Vector3d(-2, -1, 1));  // sphere top
  // The box is right of and above the image centre, the sphere left of and below it.
  EXPECT_GT(red_col, kWidth / 2);
  EXPECT_LT(red_row, kHeight / 2);
  EXPECT_LT(blue_col, kWidth / 2);
  EXPECT_GT(blue_row, kHeight / 2);
  EXPECT_TRUE(RedDominant(image.Pixel(red_col, red_row))) << Rgb(image.Pixel(red_col, red_row));
  EXPECT_TRUE(BlueDominant(image.Pixel(blue_col, blue_row)))
      << Rgb(image.Pixel(blue_col, blue_row));
  // Between them lies grey ground, neither red nor blue.
  const auto [mid_col, mid_row] = PixelOf(view, Eigen::Vector3d(0, 0, 0));
  EXPECT_FALSE(RedDominant(image.Pixel(mid_col, mid_row)));
  EXPECT_FALSE(BlueDominant(image.Pixel(mid_col, mid_row)));
}

TEST_F(OffscreenRendererTest, ImageIsNotUniform) {
  const Image image = renderer_->Render(*data_, TopDown());
  int differing = 0;
  for (size_t i = 3; i < image.rgb.size(); i += 3) {
    if (std::memcmp(&image.rgb[i], &image.rgb[0], 3) != 0) ++differing;
  }
  EXPECT_GT(differing, kWidth * kHeight / 10);
}

TEST_F(OffscreenRendererTest, HiddenGeomGroupIsNotDrawn) {
  const CameraView view = TopDown();
  const auto [col, row] = PixelOf(view, Eigen::Vector3d(2, 1, 1));
  RenderOptions options;
  ASSERT_TRUE(RedDominant(renderer_->Render(*data_, view, {}, options).Pixel(col, row)));
  options.geom_groups[2] = false;  // the red box's group
  const Image hidden = renderer_->Render(*data_, view, {}, options);
  WritePng(hidden, OutputFolder() / "top_down_group2_hidden.png");
  EXPECT_FALSE(RedDominant(hidden.Pixel(col, row))) << Rgb(hidden.Pixel(col, row));
  const auto [blue_col, blue_row] = PixelOf(view, Eigen::Vector3d(-2, -1, 1));
  EXPECT_TRUE(BlueDominant(hidden.Pixel(blue_col, blue_row)));  // group 0 still shown
}

TEST_F(OffscreenRendererTest, MarkersAndLinesAppearAtTheirProjectedPixels) {
  const CameraView view = TopDown();
  Overlay overlay;
  Marker disc;
  disc.shape = Marker::Shape::kDisc;
  disc.position = Eigen::Vector3d(-2, 2, 0.05);
  disc.radius_m = 0.4;
  disc.height_m = 0.1;
  disc.rgba = {0.0f, 0.9f, 0.0f, 1.0f};
  overlay.markers.push_back(disc);
  Polyline line;
  line.points = {Eigen::Vector3d(0, -3, 0.05), Eigen::Vector3d(3, -3, 0.05),
                 Eigen::Vector3d(3, -1, 0.05)};
  line.width_m = 0.2;
  line.rgba = {0.0f, 0.9f, 0.0f, 1.0f};
  overlay.lines.push_back(line);
  const Image image = renderer_->Render(*data_, view, overlay);
  WritePng(image, OutputFolder() / "top_down_markers_lines.png");

  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(-2, 2, 0.1), Eigen::Vector3d(1.5, -3, 0.1), Eigen::Vector3d(3, -2, 0.1)}) {
    const auto [col, row] = PixelOf(view, p);
    EXPECT_TRUE(GreenDominant(image.Pixel(col, row)))
        << p.transpose() << ": " << Rgb(image.Pixel(col, row));
  }
  const auto [col, row] = PixelOf(view, Eigen::Vector3d(1.5, -2, 0));  // off the line
  EXPECT_FALSE(GreenDominant(image.Pixel(col, row)));
}

TEST_F(OffscreenRendererTest, LabelAndLegendChangeTheImageWhereTheyAreDrawn) {
  const CameraView view = TopDown();
  Overlay plain;
  Marker marker;
  marker.shape = Marker::Shape::kSphere;
  marker.position = Eigen::Vector3d(-3, 1.5, 0.3);
  marker.radius_m = 0.3;
  marker.rgba = {1.0f, 0.8f, 0.0f, 1.0f};
  plain.markers.push_back(marker);
  Overlay annotated = plain;
  annotated.markers[0].label = "pole 7";
  annotated.legend.title = "Legend";
  annotated.legend.entries = {{"tree", {0.1f, 0.7f, 0.1f, 1.0f}},
                              {"lamp post", {1.0f, 0.8f, 0.0f, 1.0f}}};
  annotated.caption = "render_test  1 px = 3.3 cm";

  const Image without = renderer_->Render(*data_, view, plain);
  const Image with = renderer_->Render(*data_, view, annotated);
  WritePng(with, OutputFolder() / "top_down_label_legend.png");

  auto differing_in = [&](int col0, int row0, int col1, int row1) {
    int count = 0;
    for (int row = row0; row < row1; ++row) {
      for (int col = col0; col < col1; ++col) {
        if (std::memcmp(with.Pixel(col, row), without.Pixel(col, row), 3) != 0) ++count;
      }
    }
    return count;
  };
  // Legend: top-right corner. Label: just right of the marker. Caption: bottom-left corner.
  EXPECT_GT(differing_in(kWidth - 80, 0, kWidth, 40), 200);
  const auto [col, row] = PixelOf(view, marker.position);
  EXPECT_GT(differing_in(col + 8, row - 6, col + 50, row + 6), 100);
  EXPECT_GT(differing_in(0, kHeight - 20, 120, kHeight), 200);
  // Away from all three (below the legend, above the caption, right of the sphere) they agree.
  EXPECT_EQ(differing_in(150, 140, 260, 190), 0);
  // The marker itself is drawn in both.
  EXPECT_EQ(std::memcmp(with.Pixel(col, row), without.Pixel(col, row), 3), 0);
}

TEST_F(OffscreenRendererTest, LabelNearTheRightEdgeGoesLeftOfItsMarker) {
  const CameraView view = TopDown();
  Overlay plain;
  plain.markers.push_back(Marker{
      Marker::Shape::kSphere, Eigen::Vector3d(4.8, -2, 0.2), 0.2, 0, {1.0f, 1.0f, 0.0f, 1.0f}, ""});
  Overlay labelled = plain;
  labelled.markers[0].label = "edge";
  const Image without = renderer_->Render(*data_, view, plain);
  const Image with = renderer_->Render(*data_, view, labelled);
  const auto [col, row] = PixelOf(view, plain.markers[0].position);
  ASSERT_GT(col, kWidth - 30);
  int left_changed = 0;
  for (int c = col - 60; c < col - 10; ++c) {
    left_changed += std::memcmp(with.Pixel(c, row), without.Pixel(c, row), 3) != 0;
  }
  EXPECT_GT(left_changed, 30);
}

TEST_F(OffscreenRendererTest, SameSceneTwiceGivesIdenticalImages) {
  CameraView view;
  view.lookat = Eigen::Vector3d(0, 0, 0.5);
  view.distance_m = 9;
  view.azimuth_deg = 120;
  view.elevation_deg = -30;
  Overlay overlay;
  overlay.markers.push_back(Marker{Marker::Shape::kBox,
                                   Eigen::Vector3d(0, 2, 0.25),
                                   0.25,
                                   0.5,
                                   {0.9f, 0.5f, 0.1f, 1.0f},
                                   "box"});
  overlay.legend.title = "determinism";
  RenderOptions options;
  options.shadows = true;
  const Image first = renderer_->Render(*data_, view, overlay, options);
  renderer_->Render(*data_, TopDown());  // something else in between
  const Image second = renderer_->Render(*data_, view, overlay, options);
  WritePng(first, OutputFolder() / "perspective_shadows.png");
  EXPECT_EQ(first.rgb, second.rgb);
}

TEST_F(OffscreenRendererTest, RenderWritesNeitherTheModelNorTheData) {
  const mjVisual visual = model_->vis;
  const std::vector<mjtNum> qpos(data_->qpos, data_->qpos + model_->nq);
  const mjWarningStat warning = data_->warning[mjWARN_VGEOMFULL];
  renderer_->Render(*data_, TopDown());
  CameraView wide;
  wide.fovy_deg = 90;
  wide.znear_m = 0.5;
  wide.zfar_m = 20;
  renderer_->Render(*data_, wide);
  EXPECT_EQ(std::memcmp(&model_->vis, &visual, sizeof(visual)), 0);
  EXPECT_EQ(std::vector<mjtNum>(data_->qpos, data_->qpos + model_->nq), qpos);
  EXPECT_EQ(std::memcmp(&data_->warning[mjWARN_VGEOMFULL], &warning, sizeof(warning)), 0);
}

TEST_F(OffscreenRendererTest, RenderersOnSeveralThreadsShareModelAndData) {
  const CameraView view = TopDown();
  const Image expected = renderer_->Render(*data_, view);
  CameraView other_view;  // a different view at the same time, on the same model
  other_view.azimuth_deg = 30;
  std::vector<Image> images(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      OffscreenRenderer renderer(model_.get(), kWidth, kHeight);
      for (int i = 0; i < 3; ++i) {
        images[t] = renderer.Render(*data_, t == 0 ? view : other_view);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(images[0].rgb, expected.rgb);
  EXPECT_NE(images[1].rgb, expected.rgb);
  EXPECT_EQ(renderer_->Render(*data_, view).rgb, expected.rgb);
}

TEST_F(OffscreenRendererTest, ManyOverlayGeomsGrowTheScene) {
  Overlay overlay;
  Polyline spiral;
  spiral.width_m = 0.05;
  spiral.rgba = {0.0f, 0.9f, 0.9f, 1.0f};
  for (int i = 0; i <= 5000; ++i) {
    const double t = i * 0.01;
    spiral.points.emplace_back(0.1 * t * std::cos(t), 0.1 * t * std::sin(t), 0.02);
  }
  overlay.lines.push_back(spiral);
  const Image image = renderer_->Render(*data_, TopDown(), overlay);
  WritePng(image, OutputFolder() / "top_down_spiral.png");
  EXPECT_EQ(data_->warning[mjWARN_VGEOMFULL].number, 0);
  int cyan = 0;
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    if (image.rgb[i + 2] > 100 && image.rgb[i + 1] > 100 && image.rgb[i] < 60) ++cyan;
  }
  EXPECT_GT(cyan, 1000);
}

TEST_F(OffscreenRendererTest, TwoRenderersInOneThreadDoNotDisturbEachOther) {
  const CameraView view = TopDown();
  const Image alone = renderer_->Render(*data_, view);
  OffscreenRenderer other(model_.get(), 160, 120);
  const Image small = other.Render(*data_, view);
  EXPECT_EQ(small.width, 160);
  EXPECT_EQ(small.height, 120);
  EXPECT_EQ(renderer_->Render(*data_, view).rgb, alone.rgb);
  // The small image shows the same scene at half scale.
  const auto px = ProjectToPixel(view, 160, 120, Eigen::Vector3d(2, 1, 1));
  ASSERT_TRUE(px.has_value());
  EXPECT_TRUE(RedDominant(small.Pixel(static_cast<int>(px->x()), static_cast<int>(px->y()))));
}

TEST_F(OffscreenRendererTest, LargerImageThanTheModelAsksForRaisesTheOffscreenBuffer) {
  OffscreenRenderer big(model_.get(), 640, 480);
  EXPECT_GE(model_->vis.global.offwidth, 640);
  EXPECT_GE(model_->vis.global.offheight, 480);
  const Image image = big.Render(*data_, TopDown());
  EXPECT_EQ(image.width, 640);
  const auto px = ProjectToPixel(TopDown(), 640, 480, Eigen::Vector3d(-2, -1, 1));
  ASSERT_TRUE(px.has_value());
  EXPECT_TRUE(BlueDominant(image.Pixel(static_cast<int>(px->x()), static_cast<int>(px->y()))));
}

TEST_F(OffscreenRendererTest, BadSizeOrViewThrowsInputError) {
  EXPECT_THROW(OffscreenRenderer(model_.get(), 0, 100), InputError);
  EXPECT_THROW(OffscreenRenderer(model_.get(), 100, 1 << 20), InputError);
  CameraView view = TopDown();
  view.znear_m = 0;
  EXPECT_THROW(renderer_->Render(*data_, view), InputError);
}

}  // namespace
}  // namespace sws::sim
