// Flat-out spans from the drive: one way without a gap, for at least the
// minimum span; a direction change ends one span and starts the next.
#include "cosim/saturation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cosim {
namespace {

TEST(SaturationTracker, ASpanIsAnUnbrokenRunOneWayOfAtLeastTheMinimum) {
  SaturationTracker t(5e-3);
  // 490 Hz PWM at 200/255: on 1.6 ms, off 0.44 ms; never flat out.
  for (int period = 0; period < 10; ++period) {
    const double start = period * 2.04e-3;
    EXPECT_FALSE(t.Feed(start, start + 1.6e-3, 1));
    EXPECT_FALSE(t.Feed(start + 1.6e-3, start + 2.04e-3, 0));
  }
  // 255 for 400 ms in 10 us quanta (their times summed, as plans' are: not
  // exactly contiguous), then the other way for 400 ms.
  double now = 0.1;
  for (int q = 0; q < 40000; ++q, now += 10e-6) EXPECT_FALSE(t.Feed(std::nextafter(now, 1.0), now + 10e-6, 1));
  const auto forward = t.Feed(now, now + 10e-6, -1);
  ASSERT_TRUE(forward);
  EXPECT_NEAR(forward->to_s - forward->from_s, 0.4, 1e-9);
  now += 10e-6;
  for (int q = 1; q < 40000; ++q, now += 10e-6) EXPECT_FALSE(t.Feed(now, now + 10e-6, -1));
  const auto reverse = t.Close();
  ASSERT_TRUE(reverse);
  EXPECT_NEAR(reverse->to_s - reverse->from_s, 0.4, 1e-9);
  EXPECT_FALSE(t.Close());
}

TEST(SaturationTracker, OverlapClipsToTheWindow) {
  const SaturationSpan s{1.0, 2.0};
  EXPECT_DOUBLE_EQ(Overlap(s, 0.0, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(Overlap(s, 1.5, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(Overlap(s, 2.5, 10.0), 0.0);
}

}  // namespace
}  // namespace cosim
