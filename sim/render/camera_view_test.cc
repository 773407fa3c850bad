#include "sim/render/camera_view.h"

#include <gtest/gtest.h>

#include "stack/common/error.h"

namespace sws::sim {
namespace {

TEST(CameraViewTest, TopDownViewPutsPlusXRightAndPlusYUp) {
  const CameraView view = TopDownView(Eigen::Vector3d(10, 20, 0), /*view_height_m=*/40.0);
  const auto center = ProjectToPixel(view, 400, 200, Eigen::Vector3d(10, 20, 0));
  ASSERT_TRUE(center.has_value());
  EXPECT_NEAR(center->x(), 200.0, 1e-6);
  EXPECT_NEAR(center->y(), 100.0, 1e-6);
  const auto east = ProjectToPixel(view, 400, 200, Eigen::Vector3d(15, 20, 0));
  const auto north = ProjectToPixel(view, 400, 200, Eigen::Vector3d(10, 25, 0));
  ASSERT_TRUE(east && north);
  // 40 m over 200 rows: 5 px per metre at the centre's height.
  EXPECT_NEAR(east->x() - 200.0, 25.0, 1e-6);
  EXPECT_NEAR(north->y() - 100.0, -25.0, 1e-6);
}

TEST(CameraViewTest, TopDownViewClipsAroundTheCentre) {
  const CameraView view = TopDownView(Eigen::Vector3d::Zero(), 40.0, /*depth_range_m=*/30.0);
  EXPECT_NEAR(view.zfar_m - view.distance_m, 30.0, 1e-9);
  EXPECT_NEAR(view.distance_m - view.znear_m, 30.0, 1e-9);
  EXPECT_DOUBLE_EQ(view.elevation_deg, -90.0);
}

TEST(CameraViewTest, PointBehindTheCameraHasNoPixel) {
  CameraView view;
  view.lookat = Eigen::Vector3d::Zero();
  view.distance_m = 5;
  view.azimuth_deg = 0;
  view.elevation_deg = 0;  // looking along +x from (-5, 0, 0)
  EXPECT_FALSE(ProjectToPixel(view, 100, 100, Eigen::Vector3d(-6, 0, 0)).has_value());
  const auto ahead = ProjectToPixel(view, 100, 100, Eigen::Vector3d(0, 0, 0));
  ASSERT_TRUE(ahead.has_value());
  EXPECT_NEAR(ahead->x(), 50.0, 1e-9);
  // Azimuth 0 looks along +x, so +y (left in REP-103) is on the image's left.
  const auto left = ProjectToPixel(view, 100, 100, Eigen::Vector3d(0, 1, 0));
  ASSERT_TRUE(left.has_value());
  EXPECT_LT(left->x(), 50.0);
}

TEST(CameraViewTest, ValidateRejectsBadViewsNamingTheField) {
  CameraView view;
  view.zfar_m = view.znear_m / 2;
  try {
    ValidateCameraView(view);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zfar_m"), std::string::npos) << e.what();
  }
  view = CameraView{};
  view.fovy_deg = 0;
  EXPECT_THROW(ValidateCameraView(view), InputError);
  view = CameraView{};
  view.distance_m = -1;
  EXPECT_THROW(ValidateCameraView(view), InputError);
  EXPECT_NO_THROW(ValidateCameraView(CameraView{}));
}

}  // namespace
}  // namespace sws::sim
