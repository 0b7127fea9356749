// End-stop hits of a firmware run: the engine logs every hit of the plant's
// stops with its time, hands each to the live verdict as its plan becomes
// final, and `max_end_stop_hits` judges them the same live as replayed.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "cosim/engine.h"
#include "cosim/verdict.h"
#include "fixture_path.h"

namespace cosim {
namespace {

Scenario RamTheStops() {
  Scenario s;
  s.name = "ram_the_stops";
  s.firmware = test::FixtureElf("ram_the_stops");
  s.duration_s = 9.0;
  s.recording.serial_log = false;
  s.hang_timeout_s = 5.0;  // it only busy-waits between reversals: nothing observable for 2 s
  s.plant_preset = "rig";  // the geared motor through the L298N: the bridge drives the cart
  Expectation never;
  never.kind = Expectation::Kind::kEndStopHits;
  never.name = "never";
  Expectation late;
  late.kind = Expectation::Kind::kEndStopHits;
  late.name = "late";
  late.max_end_stop_hits = 1000;
  late.from_s = 4.0;
  s.expectations = {never, late};
  return s;
}

TEST(EngineEndStops, AFirmwareRammingTheStopsHitsBothAndTheVerdictSaysWhen) {
  const Scenario s = RamTheStops();
  EngineOptions options;
  options.keep_samples = true;
  auto live = std::make_shared<VerdictBuilder>(s);
  options.sink = live.get();
  Engine engine(s, options);
  RunResult r = engine.Run();
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  ASSERT_GE(r.end_stops.count, 3u) << "2 s each way on a 50 cm rail: a hit per stroke";
  ASSERT_EQ(r.end_stops.first.size(), r.end_stops.count) << "keep_samples keeps every hit";
  bool far = false, near = false;
  for (std::size_t i = 0; i < r.end_stops.first.size(); ++i) {
    const EndStopHit& hit = r.end_stops.first[i];
    far |= hit.far_stop;
    near |= !hit.far_stop;
    EXPECT_GT(hit.impact_speed_m_per_s, 0.0);
    if (i > 0) {
      EXPECT_GE(hit.t_s, r.end_stops.first[i - 1].t_s) << "in time order";
    }
    // The sample after the hit finds the cart at (or leaving) that stop.
    const auto after =
        std::find_if(r.samples.begin(), r.samples.end(), [&](const Sample& x) { return x[kColTime_s] >= hit.t_s; });
    ASSERT_NE(after, r.samples.end());
    EXPECT_NEAR((*after)[kColCartPosition_m], hit.far_stop ? 0.45 : -0.05, 0.01) << "hit at " << hit.t_s;
  }
  EXPECT_TRUE(far);
  EXPECT_TRUE(near);
  EXPECT_GT(r.end_stops.first[0].t_s, 0.5) << "the cart needs time to reach a stop";

  // Live (hits handed over as plans became final) and replayed agree.
  RunResult streamed;
  streamed.live_sink = live;
  const auto replayed = EvaluateExpectations(s, r);
  const auto judged = EvaluateExpectations(s, streamed);
  ASSERT_EQ(replayed.size(), 2u);
  ASSERT_EQ(judged.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(replayed[i].message, judged[i].message);
    EXPECT_EQ(replayed[i].passed, judged[i].passed);
  }
  EXPECT_FALSE(judged[0].passed);
  EXPECT_EQ(judged[0].measured, double(r.end_stops.count));
  EXPECT_NE(judged[0].message.find("; first at "), std::string::npos) << judged[0].message;
  EXPECT_TRUE(judged[1].passed);
  EXPECT_LT(*judged[1].measured, double(r.end_stops.count)) << "the window from 4 s counts fewer";
}

}  // namespace
}  // namespace cosim
