// What the hold, release and disturb steps give the plant (its surroundings),
// as both runners use them.
#include "cosim/stimuli.h"

#include <gtest/gtest.h>

#include <numbers>

#include "cosim/cycles.h"
#include "test_units.h"

namespace cosim {
namespace {

using test::kDeg;

TEST(Stimuli, TheHandHoldsWhereItTookThePendulumAndTheSurroundingsFollowIt) {
  Stimuli st(kMegaCpuHz, std::numbers::pi / 2, 180 * kDeg);
  st.Hold(0.0, 10 * kDeg, test::MegaCycleAt(1.0));
  EXPECT_TRUE(st.surroundings().hand.holding);
  EXPECT_DOUBLE_EQ(st.surroundings().hand.target_rad, 10 * kDeg);
  EXPECT_TRUE(st.Update(test::MegaCycleAt(1.025)));  // 4.5 deg in 25 ms at 180 deg/s
  EXPECT_NEAR(st.surroundings().hand.target_rad, 5.5 * kDeg, 1e-12);
  EXPECT_TRUE(st.Update(test::MegaCycleAt(1.2)));
  EXPECT_FALSE(st.Update(test::MegaCycleAt(1.3))) << "there: nothing changes";
  st.Release();
  EXPECT_FALSE(st.surroundings().hand.holding);
  EXPECT_FALSE(st.holding());
  EXPECT_FALSE(st.Update(test::MegaCycleAt(1.4))) << "a free pendulum: the hand does not move";
}

TEST(Stimuli, ANewHandRateHoldsFromTheNextMove) {
  Stimuli st(kMegaCpuHz, std::numbers::pi / 2, 180 * kDeg);
  st.Hold(0.0, 10 * kDeg, test::MegaCycleAt(1.0));
  st.SetHandRate(20 * kDeg);
  EXPECT_TRUE(st.Update(test::MegaCycleAt(1.1)));  // 2 deg in 100 ms
  EXPECT_NEAR(st.surroundings().hand.target_rad, 8 * kDeg, 1e-12);
}

TEST(Stimuli, PushesAddUpWhileTheyOverlapAndEndOnUpdate) {
  Stimuli st(kMegaCpuHz, std::numbers::pi / 2, 1.0);
  st.Disturb(DisturbStep{1.0, 0.3, ForcePoint::kCart}, test::MegaCycleAt(0.0));
  st.Disturb(DisturbStep{0.5, 0.1, ForcePoint::kCart}, test::MegaCycleAt(0.1));
  EXPECT_EQ(st.surroundings().disturbance.cart_force_n, 1.5);
  EXPECT_EQ(st.next_push_end(), test::MegaCycleAt(0.2));
  EXPECT_FALSE(st.Update(test::MegaCycleAt(0.15)));
  EXPECT_TRUE(st.Update(test::MegaCycleAt(0.2)));
  EXPECT_EQ(st.surroundings().disturbance.cart_force_n, 1.0);
  EXPECT_TRUE(st.Update(test::MegaCycleAt(0.3)));
  EXPECT_EQ(st.surroundings().disturbance.cart_force_n, 0.0);
}

TEST(Stimuli, AHeldPendulumDoesNotFallAndAReleaseRestartsThePeak) {
  Stimuli st(kMegaCpuHz, std::numbers::pi / 2, 1.0);
  EXPECT_FALSE(st.Observe(0.0, 5 * kDeg));  // up
  EXPECT_NEAR(st.fall().peak_deg(), 5.0, 1e-12);
  st.Hold(100 * kDeg, 5 * kDeg, test::MegaCycleAt(0.1));
  EXPECT_FALSE(st.Observe(0.2, 120 * kDeg)) << "held: no fall";
  st.Release();
  EXPECT_EQ(st.fall().peak_deg(), 0.0);
  EXPECT_FALSE(st.Observe(0.3, 120 * kDeg)) << "never up since the release";
  EXPECT_FALSE(st.Observe(0.4, 10 * kDeg));
  EXPECT_TRUE(st.Observe(0.5, 95 * kDeg));
  EXPECT_EQ(st.fall().fell_at_s(), 0.5);
}

}  // namespace
}  // namespace cosim
