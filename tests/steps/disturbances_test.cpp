// Pushes superpose: overlapping `disturb` steps add up for as long as both act.
#include "cosim/disturbances.h"

#include <gtest/gtest.h>

#include "cosim/cycles.h"
#include "test_units.h"

namespace cosim {
namespace {

TEST(Disturbances, OverlappingPushesAddUpAndEndOneByOne) {
  Disturbances d(kMegaCpuHz);
  d.Push({1.0, 0.3, ForcePoint::kCart}, test::MegaCycleAt(0.2));     // 0.2 .. 0.5 s
  d.Push({0.5, 0.1, ForcePoint::kCart}, test::MegaCycleAt(0.3));     // 0.3 .. 0.4 s
  d.Push({-0.25, 0.2, ForcePoint::kCart}, test::MegaCycleAt(0.35));  // 0.35 .. 0.55 s
  EXPECT_DOUBLE_EQ(d.Sum().cart_force_n, 1.25);
  EXPECT_EQ(d.next_end(), test::MegaCycleAt(0.4));
  EXPECT_FALSE(d.Expire(test::MegaCycleAt(0.39)));
  EXPECT_TRUE(d.Expire(test::MegaCycleAt(0.4)));
  EXPECT_DOUBLE_EQ(d.Sum().cart_force_n, 0.75);
  EXPECT_TRUE(d.Expire(test::MegaCycleAt(0.5)));
  EXPECT_DOUBLE_EQ(d.Sum().cart_force_n, -0.25);
  EXPECT_TRUE(d.Expire(test::MegaCycleAt(0.55)));
  EXPECT_DOUBLE_EQ(d.Sum().cart_force_n, 0.0);
  EXPECT_EQ(d.next_end(), Cycles{~std::uint64_t{0}});
}

TEST(Disturbances, CartAndPendulumPushesAreKeptApart) {
  Disturbances d(kMegaCpuHz);
  d.Push({2.0, 1.0, ForcePoint::kCart}, test::MegaCycleAt(0.0));
  d.Push({0.2, 1.0, ForcePoint::kPendulumCom}, test::MegaCycleAt(0.0));
  d.Push({0.3, 0.5, ForcePoint::kPendulumCom}, test::MegaCycleAt(0.1));
  const plant::Disturbance sum = d.Sum();
  EXPECT_DOUBLE_EQ(sum.cart_force_n, 2.0);
  EXPECT_DOUBLE_EQ(sum.pendulum_force_n, 0.5);
  EXPECT_EQ(sum.pendulum_point, plant::PendulumForcePoint::kCom);
}

TEST(Disturbances, ZeroDurationLastsTheRun) {
  Disturbances d(kMegaCpuHz);
  d.Push({1.0, 0.0, ForcePoint::kPendulumTip}, test::MegaCycleAt(1.0));
  EXPECT_FALSE(d.Expire(test::MegaCycleAt(1e6)));
  EXPECT_DOUBLE_EQ(d.Sum().pendulum_force_n, 1.0);
}

}  // namespace
}  // namespace cosim
