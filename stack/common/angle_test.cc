#include "stack/common/angle.h"

#include <gtest/gtest.h>

namespace sws {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapAngle(M_PI), M_PI);       // pi is inside (-pi, pi]
  EXPECT_DOUBLE_EQ(WrapAngle(-M_PI), M_PI);      // -pi is not
  EXPECT_NEAR(WrapAngle(3 * M_PI + 0.1), -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(WrapAngle(-7.0), -7.0 + 2 * M_PI, 1e-12);
  for (double a = -20; a < 20; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GT(w, -M_PI);
    EXPECT_LE(w, M_PI);
    EXPECT_NEAR(std::remainder(a - w, 2 * M_PI), 0.0, 1e-9);
  }
}

TEST(AngleDifference, IsShortestSignedTurn) {
  EXPECT_NEAR(AngleDifference(0.1, -0.1), 0.2, 1e-12);
  EXPECT_NEAR(AngleDifference(M_PI - 0.1, -M_PI + 0.1), -0.2, 1e-12);
}

}  // namespace sws
