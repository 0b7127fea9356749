// A sweep over a disturb step's size, and the limit it finds: the last value
// before the first run with another outcome ("the largest push it recovers
// from"), checked against a range.
#include <gtest/gtest.h>

#include <variant>

#include "cosim/scenario_parameters.h"
#include "cosim/sweep.h"
#include "scenario_dir_test.h"

namespace cosim {
namespace {

using SweepLimitLoaderTest = test::ScenarioDirTest;

constexpr const char* kSweepLimitHead =
    "name: t\nfirmware: fw/hello.elf\nduration: 10 s\n"
    "steps:\n  - {at: 1 s, hold: 0 deg}\n  - {at: 2 s, disturb: {force: 1 N, duration: 100 ms, point: tip}}\n";

TEST(StepParameter, NamesADisturbStepByIndex) {
  const auto force = ParseStepParameter("steps[12].disturb.force_n");
  ASSERT_TRUE(force);
  EXPECT_EQ(force->step_index, 12u);
  EXPECT_EQ(force->field, "force_n");
  EXPECT_EQ(ParseStepParameter("steps[0].disturb.duration")->field, "duration_s");
  EXPECT_FALSE(ParseStepParameter("steps[].disturb.force"));
  EXPECT_FALSE(ParseStepParameter("steps[1].hold.angle"));
  EXPECT_FALSE(ParseStepParameter("plant.cart_mass"));
  // A sweep takes the YAML names; `set` steps (ResolveParameter) take none of them.
  EXPECT_EQ(ResolveSweepParameter("steps[1].disturb.force")->stored, "steps[1].disturb.force_n");
  EXPECT_EQ(ResolveSweepParameter("steps[1].disturb.duration")->dimension, Dimension::kTime);
  EXPECT_FALSE(ResolveSweepParameter("steps[1].disturb.force_n"));
  EXPECT_FALSE(ResolveParameter("steps[1].disturb.force"));
}

TEST(StepParameter, EachRunGetsItsOwnForce) {
  Scenario s;
  s.steps.push_back({TimedStep::Anchor::kAt, 1.0, HoldStep{}});
  s.steps.push_back({TimedStep::Anchor::kAt, 2.0, DisturbStep{1.0, 0.1, ForcePoint::kPendulumTip}});
  s.sweep = Sweep{"steps[1].disturb.force_n", SweepKind::kNumber, {{"50 mN", 0.05}, {"70 mN", 0.07}}, {}, {}};
  const auto points = ExpandSweep(s);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<DisturbStep>(points[1].scenario.steps[1].action).force_n, 0.07);
  EXPECT_DOUBLE_EQ(std::get<DisturbStep>(points[1].scenario.steps[1].action).duration_s, 0.1);
  EXPECT_EQ(points[1].label, "2-force_n=0.07");
  EXPECT_THROW(ApplyParameter(s, "steps[0].disturb.force_n", 1.0), std::invalid_argument) << "a hold step";
}

TEST_F(SweepLimitLoaderTest, ReadsALimit) {
  const Scenario s = Load(std::string(kSweepLimitHead) +
                          "sweep:\n  parameter: steps[1].disturb.force\n  values: [20 mN, 40 mN, 60 mN]\n"
                          "  expect:\n    - {outcome: completed, up_to: [30 mN, 50 mN]}\n"
                          "    - {metric: peak_angle, trend: increasing}\n");
  ASSERT_TRUE(s.sweep);
  EXPECT_EQ(s.sweep->parameter, "steps[1].disturb.force_n");
  ASSERT_EQ(s.sweep->limits.size(), 1u);
  const SweepLimit& limit = s.sweep->limits[0];
  EXPECT_EQ(limit.outcome, "completed");
  EXPECT_DOUBLE_EQ(limit.low, 0.03);
  EXPECT_DOUBLE_EQ(limit.high, 0.05);
  EXPECT_EQ(limit.unit, "N");
  EXPECT_EQ(limit.name, "outcome completed up to a value in [30 mN, 50 mN]");
  EXPECT_EQ(limit.source_line, 11);
  EXPECT_EQ(s.sweep->trends.size(), 1u);
}

TEST_F(SweepLimitLoaderTest, BadStepSweeps) {
  const std::string head = kSweepLimitHead;
  EXPECT_EQ(ErrorOf(head + "sweep:\n  parameter: steps[2].disturb.force\n  values: [1 N, 2 N]\n"),
            "s.yaml:8:14: expected a step index below 2 (the scenario's steps) in `sweep.parameter`, got "
            "steps[2].disturb.force");
  EXPECT_EQ(ErrorOf(head + "sweep:\n  parameter: steps[0].disturb.force\n  values: [1 N, 2 N]\n"),
            "s.yaml:8:14: expected `steps[0]` to be a disturb step for `sweep.parameter`, got another action");
  EXPECT_EQ(ErrorOf(head + "sweep:\n  parameter: steps[1].disturb.force\n  values: [1 N, 2 s]\n"),
            "s.yaml:9:17: expected a force (N, mN) for `sweep.values[1]`, got a time `2 s`");
  EXPECT_EQ(ErrorOf(head + "sweep:\n  parameter: steps[1].disturb.force\n  values: [2 N, 1 N]\n"
                           "  expect: [{outcome: completed, up_to: [1 N, 2 N]}]\n"),
            "s.yaml:10:12: expected `sweep.values` in increasing order for a limit (`up_to`), got `sweep.values[1]` "
            "not above the one before");
  EXPECT_EQ(ErrorOf(head + "sweep:\n  parameter: steps[1].disturb.force\n  values: [1 N, 2 N]\n"
                           "  expect: [{outcome: completed, up_to: [3 N, 2 N]}]\n"),
            "s.yaml:10:40: expected low <= high in `sweep.expect[0].up_to`, got 3 N > 2 N");
  EXPECT_EQ(ErrorOf(head + "sweep:\n  parameter: steps[1].disturb.force\n  values: [1 N, 2 N]\n"
                           "  expect: [{outcome: upright, up_to: [1 N, 2 N]}]\n"),
            "s.yaml:10:22: expected one of completed, fell, crashed, hung, watchdog_reset, wall_clock_limit for "
            "`sweep.expect[0].outcome`, got `upright`");
}

Sweep PushSweep() {
  Sweep sweep{"steps[4].disturb.force_n",
              SweepKind::kNumber,
              {{"20 mN", 0.02}, {"40 mN", 0.04}, {"60 mN", 0.06}, {"80 mN", 0.08}},
              {},
              {}};
  sweep.limits.push_back({"largest push", "completed", 0.03, 0.05, "N", 9});
  return sweep;
}

TEST(SweepLimit, TheLastValueBeforeTheFirstOtherOutcome) {
  const auto pass = EvaluateLimits(PushSweep(), {"completed", "completed", "fell", "completed"});
  ASSERT_EQ(pass.size(), 1u);
  EXPECT_TRUE(pass[0].passed) << pass[0].message;
  EXPECT_EQ(pass[0].name, "largest push");
  EXPECT_EQ(pass[0].source_line, 9);
  EXPECT_EQ(pass[0].message,
            "outcome completed up to 0.04 N (0.06 N: fell), expected the last in [0.03, 0.05] N for force_n");

  const auto too_weak = EvaluateLimits(PushSweep(), {"completed", "fell", "fell", "fell"});
  EXPECT_FALSE(too_weak[0].passed);
  EXPECT_EQ(too_weak[0].message,
            "outcome completed up to 0.02 N (0.04 N: fell), expected the last in [0.03, 0.05] N for force_n");
}

TEST(SweepLimit, NoLimitInsideTheSweepFails) {
  const auto first = EvaluateLimits(PushSweep(), {"fell", "fell", "fell", "fell"});
  EXPECT_FALSE(first[0].passed);
  EXPECT_EQ(first[0].message,
            "outcome fell already at the first value 0.02 N, expected the last in [0.03, 0.05] N for force_n");
  const auto beyond = EvaluateLimits(PushSweep(), {"completed", "completed", "completed", "completed"});
  EXPECT_FALSE(beyond[0].passed);
  EXPECT_EQ(beyond[0].message,
            "outcome completed at every value up to 0.08 N (the limit lies beyond the sweep), expected the last in "
            "[0.03, 0.05] N for force_n");
}

}  // namespace
}  // namespace cosim
