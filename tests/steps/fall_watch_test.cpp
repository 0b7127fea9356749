// The peak counts from the last release and survives a hold; only a free
// pendulum that has been up can fall, and it falls once.
#include "cosim/fall_watch.h"

#include <gtest/gtest.h>

#include <numbers>

#include "test_units.h"

namespace cosim {
namespace {

using test::kDeg;

TEST(FallWatch, PeakCountsFromTheReleaseAndSurvivesAHold) {
  FallWatch w(90 * kDeg);
  w.Observe(0.0, 20 * kDeg, false);
  EXPECT_NEAR(w.peak_deg(), 20.0, 1e-12);
  w.OnHold();
  w.Observe(0.1, 40 * kDeg, true);  // held: not the free pendulum's
  EXPECT_NEAR(w.peak_deg(), 20.0, 1e-12);
  w.OnRelease();
  EXPECT_EQ(w.peak_deg(), 0.0);
  w.Observe(0.2, -7 * kDeg, false);
  EXPECT_NEAR(w.peak_deg(), 7.0, 1e-12);
  w.OnHold();  // the run may end held: the free swing before stays the peak
  EXPECT_NEAR(w.peak_deg(), 7.0, 1e-12);
}

TEST(FallWatch, FallsOnceAfterBeingUpAndKeepsTrackingThePeak) {
  FallWatch w(90 * kDeg);
  EXPECT_FALSE(w.Observe(0.0, 10 * kDeg, false));
  EXPECT_TRUE(w.Observe(0.5, 91 * kDeg, false));
  EXPECT_EQ(w.fell_at_s(), 0.5);
  EXPECT_FALSE(w.Observe(0.6, 170 * kDeg, false));
  EXPECT_EQ(w.fell_at_s(), 0.5);
  EXPECT_NEAR(w.peak_deg(), 170.0, 1e-9);
}

TEST(FallWatch, NeverUpNeverFalls) {
  FallWatch w(90 * kDeg);
  EXPECT_FALSE(w.Observe(0.0, -std::numbers::pi, false));  // hanging
  EXPECT_FALSE(w.Observe(0.1, 120 * kDeg, false));
  EXPECT_FALSE(w.fell_at_s());
  EXPECT_EQ(w.peak_deg(), 0.0);
}

TEST(FallWatch, AHoldMakesItIneligibleUntilUpAgain) {
  FallWatch w(90 * kDeg);
  w.Observe(0.0, 10 * kDeg, false);
  w.OnHold();
  w.OnRelease();
  EXPECT_FALSE(w.Observe(1.0, 100 * kDeg, false));  // released already past the fall angle
  EXPECT_FALSE(w.fell_at_s());
}

TEST(FallWatch, AnglesAreTakenFromUprightWhateverTheTurns) {
  FallWatch w(90 * kDeg);
  EXPECT_FALSE(w.Observe(0.0, 2 * std::numbers::pi + 5 * kDeg, false));  // a turn and 5 deg: up
  EXPECT_NEAR(w.peak_deg(), 5.0, 1e-9);
  EXPECT_TRUE(w.Observe(0.1, -2 * std::numbers::pi - 95 * kDeg, false));
}

}  // namespace
}  // namespace cosim
