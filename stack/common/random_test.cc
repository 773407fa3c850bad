#include "stack/common/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sws {

TEST(RandomStream, SameSeedAndNameGiveSameNumbers) {
  RandomStream a(42, "lidar"), b(42, "lidar");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.NextU64(), b.NextU64());
}

TEST(RandomStream, DifferentNamesOrSeedsDiffer) {
  RandomStream a(42, "lidar"), b(42, "gps"), c(43, "lidar");
  int same_ab = 0, same_ac = 0;
  for (int i = 0; i < 1000; ++i) {
    const uint64_t x = a.NextU64();
    same_ab += x == b.NextU64();
    same_ac += x == c.NextU64();
  }
  EXPECT_EQ(same_ab, 0);
  EXPECT_EQ(same_ac, 0);
}

TEST(RandomStream, UniformAndNormalMoments) {
  RandomStream r(7, "moments");
  const int n = 200000;
  double su = 0, suu = 0, sn = 0, snn = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    suu += u * u;
    const double z = r.Normal();
    sn += z;
    snn += z * z;
  }
  // Standard errors: uniform mean 0.29/sqrt(n) = 6.5e-4, normal mean 1/sqrt(n) = 2.2e-3.
  EXPECT_NEAR(su / n, 0.5, 4 * 6.5e-4);
  EXPECT_NEAR(suu / n - std::pow(su / n, 2), 1.0 / 12, 1e-3);
  EXPECT_NEAR(sn / n, 0.0, 4 * 2.2e-3);
  EXPECT_NEAR(snn / n, 1.0, 4 * std::sqrt(2.0 / n));
}

TEST(RandomStream, UniformIntCoversRangeEvenly) {
  RandomStream r(3, "int");
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const int64_t k = r.UniformInt(-3, 3);
    ASSERT_GE(k, -3);
    ASSERT_LE(k, 3);
    ++counts[k + 3];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // 4 sigma of binomial(70000, 1/7)
}

TEST(RandomStream, DerivedStreamsAreIndependentOfParentDraws) {
  RandomStream parent(9, "root");
  const RandomStream child_before = parent.Derive("child");
  parent.NextU64();
  RandomStream child_after = parent.Derive("child");
  RandomStream c1 = child_before;
  EXPECT_EQ(c1.NextU64(), child_after.NextU64());
}

}  // namespace sws
