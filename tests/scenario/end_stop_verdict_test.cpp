// `max_end_stop_hits`: the hits in the expectation's window against the
// limit, the first ones listed with their times; the same live as replayed.
// And a bound's message reports the sample nearest its limit (an `above:`
// check its minimum, not a max |v|).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "cosim/compare_op.h"
#include "cosim/verdict.h"

namespace cosim {
namespace {

// 1 ms samples of a cart moving from x0 by dx per sample.
RunResult Ramp(int samples, double x0_m, double dx_m) {
  RunResult r;
  for (int i = 0; i < samples; ++i) {
    Sample s;
    s.cycle = Cycles{16'000 * std::uint64_t(i)};
    s[kColTime_s] = 1e-3 * i;
    s[kColCartPosition_m] = x0_m + dx_m * i;
    r.samples.push_back(s);
  }
  return r;
}

Expectation EndStops(std::string name, std::uint64_t max_hits, double from_s = 0.0,
                     std::optional<double> to_s = std::nullopt) {
  Expectation e;
  e.kind = Expectation::Kind::kEndStopHits;
  e.name = std::move(name);
  e.max_end_stop_hits = max_hits;
  e.from_s = from_s;
  e.to_s = to_s;
  return e;
}

Expectation Bound(CompareOp op, double value) {
  Expectation e;
  e.kind = Expectation::Kind::kBound;
  e.name = "x " + std::string(CompareSymbol(op));
  e.condition = {"cart_position_m", op, value, std::nullopt};
  return e;
}

TEST(EndStopVerdict, CountsTheHitsInTheWindowAndListsTheFirst) {
  Scenario sc;
  sc.expectations = {EndStops("never", 0), EndStops("a few", 5), EndStops("late", 0, 0.05),
                     EndStops("early window", 1, 0.0, 0.0125)};
  RunResult run = Ramp(100, 0.0, 1e-3);
  for (int i = 0; i < 6; ++i) {
    run.end_stops.Add({0.010 + 0.002 * i, i % 2 == 0, 0.25 + 0.01 * i}, true);
  }
  const std::vector<ExpectationResult> r = EvaluateExpectations(sc, run);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_EQ(r[0].measured, 6.0);
  EXPECT_EQ(r[0].message,
            "6 end-stop hits, expected at most 0; first at 0.0100 s (far stop, 0.25 m/s), then 0.0120 s (near stop, "
            "0.26 m/s), 0.0140 s (far stop, 0.27 m/s) and 3 more");
  EXPECT_FALSE(r[1].passed) << "6 > 5";
  EXPECT_TRUE(r[2].passed) << "no hit after 50 ms";
  EXPECT_EQ(r[2].message, "0 end-stop hits, expected at most 0");
  EXPECT_FALSE(r[3].passed) << "two hits (10 ms, 12 ms) inside [0, 12.5 ms]";
  EXPECT_EQ(r[3].measured, 2.0);
  EXPECT_EQ(ExitCodeFor(sc, run, r), 1);
}

TEST(EndStopVerdict, LiveHitsGiveTheVerdictOfTheKeptOnes) {
  Scenario sc;
  sc.expectations = {EndStops("never", 0), EndStops("window", 1, 0.02, 0.04)};
  RunResult kept = Ramp(60, 0.0, 1e-3);
  for (double t : {0.015, 0.021, 0.033, 0.055}) kept.end_stops.Add({t, true, 0.1}, true);
  auto live = std::make_shared<VerdictBuilder>(sc);
  // Hits reach a live verdict after the samples around them (a plan is final only at its end).
  for (const Sample& s : kept.samples) live->OnSample(s);
  for (const EndStopHit& hit : kept.end_stops.first) live->OnEndStopHit(hit);
  RunResult streamed;
  streamed.live_sink = live;
  const auto a = EvaluateExpectations(sc, kept), b = EvaluateExpectations(sc, streamed);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].message, b[i].message);
    EXPECT_EQ(a[i].passed, b[i].passed);
  }
  EXPECT_EQ(a[1].measured, 2.0);
  EXPECT_FALSE(a[1].passed);
}

TEST(EndStopLog, KeepsTheFirstFewUnlessAskedForAll) {
  EndStopLog log;
  for (int i = 0; i < 20; ++i) log.Add({double(i), false, 0.0}, false);
  EXPECT_EQ(log.count, 20u);
  EXPECT_EQ(log.first.size(), EndStopLog::kKept);
  EXPECT_EQ(log.first.back().t_s, double(EndStopLog::kKept - 1));
  EXPECT_EQ(DescribeEndStopHits(0, {}), "no end-stop hits");
  EXPECT_EQ(DescribeEndStopHits(1, {{1.5, false, 0.5}}), "1 end-stop hit, first at 1.5000 s (near stop, 0.5 m/s)");
}

TEST(BoundVerdict, EachComparisonReportsTheSampleNearestItsLimit) {
  // x from -0.30 m to +0.09 m: every bound below holds.
  const RunResult run = Ramp(40, -0.30, 0.01);
  Scenario sc;
  sc.expectations = {Bound(CompareOp::kAbove, -0.5),    Bound(CompareOp::kAtLeast, -0.3),
                     Bound(CompareOp::kBelow, 0.1),     Bound(CompareOp::kAtMost, 0.1),
                     Bound(CompareOp::kAbsBelow, 0.31), Bound(CompareOp::kAbsAbove, -1.0)};
  const std::vector<ExpectationResult> r = EvaluateExpectations(sc, run);
  ASSERT_EQ(r.size(), 6u);
  for (const ExpectationResult& e : r) EXPECT_TRUE(e.passed) << e.name << ": " << e.message;
  EXPECT_EQ(r[0].message, "held at all 40 samples (min cart_position_m -0.3)");
  EXPECT_EQ(r[0].measured, -0.30);
  EXPECT_EQ(r[1].message, "held at all 40 samples (min cart_position_m -0.3)");
  EXPECT_EQ(r[2].message, "held at all 40 samples (max cart_position_m 0.09)");
  EXPECT_NEAR(*r[2].measured, 0.09, 1e-12);
  EXPECT_EQ(r[3].message, "held at all 40 samples (max cart_position_m 0.09)");
  EXPECT_EQ(r[4].message, "held at all 40 samples (max |cart_position_m| 0.3)");
  // The sample nearest 0: -0.30 + 0.01 * 30 = 0 up to rounding.
  EXPECT_LT(*r[5].measured, 1e-12);
  EXPECT_EQ(r[5].message.rfind("held at all 40 samples (min |cart_position_m| ", 0), 0u) << r[5].message;
}

}  // namespace
}  // namespace cosim
