// The hand takes the pendulum where it is and moves at its rate, the short way.
#include "cosim/hand.h"

#include <gtest/gtest.h>

#include <numbers>

#include "cosim/cycles.h"
#include "test_units.h"

namespace cosim {
namespace {

using test::kDeg;

TEST(Hand, TakesThePendulumWhereItIsThenMovesAtItsRate) {
  Hand h(kMegaCpuHz);
  h.Hold(0.0, 10 * kDeg, FromSeconds(1.0, kMegaCpuHz));
  EXPECT_TRUE(h.holding());
  EXPECT_DOUBLE_EQ(h.held_at_rad(), 10 * kDeg);
  EXPECT_TRUE(h.Follow(FromSeconds(1.025, kMegaCpuHz), 180 * kDeg));  // 4.5 deg in 25 ms
  EXPECT_NEAR(h.held_at_rad(), 5.5 * kDeg, 1e-12);
  EXPECT_TRUE(h.Follow(FromSeconds(1.1, kMegaCpuHz), 180 * kDeg));
  EXPECT_DOUBLE_EQ(h.held_at_rad(), 0.0);
  EXPECT_FALSE(h.Follow(FromSeconds(1.2, kMegaCpuHz), 180 * kDeg));
  h.Release();
  EXPECT_FALSE(h.holding());
}

TEST(Hand, GoesTheShorterWayRound) {
  Hand h(kMegaCpuHz);
  // The pendulum a turn on (370 deg): holding 0 deg means 360 deg, not back a turn.
  h.Hold(0.0, 370 * kDeg, Cycles{0});
  h.Follow(FromSeconds(1.0, kMegaCpuHz), 180 * kDeg);
  EXPECT_NEAR(h.held_at_rad(), 360 * kDeg, 1e-12);
}

TEST(Hand, AHoldWhileHoldingKeepsWhereItIs) {
  Hand h(kMegaCpuHz);
  h.Hold(0.0, 0.0, Cycles{0});
  EXPECT_FALSE(h.Follow(FromSeconds(0.5, kMegaCpuHz), 100 * kDeg));  // a runner follows at every wake
  h.Hold(20 * kDeg, 50 * kDeg, FromSeconds(0.5, kMegaCpuHz));        // the pendulum's angle no longer matters
  EXPECT_DOUBLE_EQ(h.held_at_rad(), 0.0);
  h.Follow(FromSeconds(0.6, kMegaCpuHz), 100 * kDeg);
  EXPECT_NEAR(h.held_at_rad(), 10 * kDeg, 1e-12);
}

}  // namespace
}  // namespace cosim
