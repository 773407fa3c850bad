#include "stack/common/time.h"

#include <gtest/gtest.h>

namespace sws {

TEST(Time, ArithmeticIsExactInNanoseconds) {
  const Time t = Time::FromNanoseconds(1'000'000'123);
  const Duration d = Duration::Milliseconds(25);
  EXPECT_EQ((t + d).nanoseconds(), 1'025'000'123);
  EXPECT_EQ(((t + d) - t), d);
  EXPECT_EQ(Duration::Seconds(0.0025).nanoseconds(), 2'500'000);
  EXPECT_EQ(Duration::Seconds(-1.5).nanoseconds(), -1'500'000'000);
  EXPECT_LT(t, t + Duration::Nanoseconds(1));
}

TEST(Time, SecondsRoundTrip) {
  EXPECT_DOUBLE_EQ(Time::FromSeconds(12.5).seconds(), 12.5);
  // 0.1 s steps accumulate without drift because time is integral.
  Time t;
  for (int i = 0; i < 1000; ++i) t += Duration::Seconds(0.1);
  EXPECT_EQ(t.nanoseconds(), 100'000'000'000);
}

}  // namespace sws
