// EdgePredictor: the next bridge pin edge from the last four.
#include "cosim/edge_predictor.h"

#include <gtest/gtest.h>

namespace cosim {
namespace {

TEST(EdgePredictor, NeedsFourEdges) {
  EdgePredictor p;
  for (std::uint64_t c : {100u, 400u, 1100u}) {
    p.Record(Cycles{c});
    EXPECT_FALSE(p.Next().has_value());
  }
  p.Record(Cycles{1400});
  ASSERT_TRUE(p.Next().has_value());
}

TEST(EdgePredictor, AHardwarePwmsEdgesComeAPeriodAfterTheSamePhase) {
  // Timer3 at 490 Hz: 32 640 cycles a period, high 13 056 (duty 0.4).
  constexpr std::uint64_t kPeriod = 32'640, kHigh = 13'056, kStart = 37;
  EdgePredictor p;
  for (std::uint64_t n = 0; n < 10; ++n) {
    const std::uint64_t edge = kStart + (n / 2) * kPeriod + (n % 2) * kHigh;
    if (n >= 4) {
      ASSERT_TRUE(p.Next().has_value());
      EXPECT_EQ(p.Next()->count, edge) << "edge " << n;
    }
    p.Record(Cycles{edge});
  }
}

TEST(EdgePredictor, ANewDutyMissesItsOwnEdgeOnce) {
  EdgePredictor p;
  for (std::uint64_t c : {0u, 300u, 1000u, 1300u}) p.Record(Cycles{c});
  EXPECT_EQ(p.Next()->count, 2000u);  // the rise: a period after the last rise
  p.Record(Cycles{2000});
  EXPECT_EQ(p.Next()->count, 2300u);
  p.Record(Cycles{2500});  // the fall came late: a longer pulse
  EXPECT_EQ(p.Next()->count, 3000u) << "the rises keep their period";
  p.Record(Cycles{3000});
  // Fall to fall was 1200 cycles across the change: late by it once,
  EXPECT_EQ(p.Next()->count, 3700u);
  p.Record(Cycles{3500});
  EXPECT_EQ(p.Next()->count, 4000u);
  p.Record(Cycles{4000});
  EXPECT_EQ(p.Next()->count, 4500u) << "then on the new pulse";
}

TEST(EdgePredictor, NoPredictionWhereThePatternPointsBackward) {
  EdgePredictor p;
  // A burst after a long pause: e2 + (e2 - e0) falls before the latest edge.
  for (std::uint64_t c : {0u, 10u, 20u, 100'000u}) p.Record(Cycles{c});
  EXPECT_FALSE(p.Next().has_value());
}

}  // namespace
}  // namespace cosim
