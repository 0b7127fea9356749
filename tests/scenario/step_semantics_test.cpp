// The steps mean one thing in both runners (cosim::steps): the same step list
// run by the firmware engine (a real sketch, the rig unwired so the plant is
// the free pendulum) and by the model runner (no gains: no force) holds,
// releases, pushes, tracks the peak and finds the fall alike. Then one test
// per way the two copies used to disagree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cosim/engine.h"
#include "cosim/mil_runner.h"
#include "fixture_path.h"
#include "scenario_dir_test.h"
#include "test_units.h"

namespace cosim {
namespace {

using test::kDeg;

TimedStep StepAt(double time_s, StepAction action) {
  TimedStep step;
  step.time_s = time_s;
  step.action = std::move(action);
  return step;
}
TimedStep StepAfter(double delay_s, StepAction action) {
  TimedStep step = StepAt(delay_s, std::move(action));
  step.anchor = TimedStep::Anchor::kAfter;
  return step;
}

// Held from the start, pushed (two cart pushes that overlap, one at the tip),
// let go, caught by the hand as it passes 45 deg, let go again to fall.
std::vector<TimedStep> HoldPushReleaseCatchFall() {
  WaitUntilStep past_45;
  past_45.condition = {"theta_deg", CompareOp::kAbsAbove, 45.0, std::nullopt};
  past_45.timeout_s = 2.0;
  return {
      StepAt(0.0, HoldStep{10 * kDeg}),
      StepAt(0.2, DisturbStep{1.0, 0.3, ForcePoint::kCart}),           // 0.2 .. 0.5 s
      StepAt(0.25, DisturbStep{0.2, 0.05, ForcePoint::kPendulumTip}),  // 0.25 .. 0.3 s, while held
      StepAt(0.3, DisturbStep{0.5, 0.1, ForcePoint::kCart}),           // 0.3 .. 0.4 s: 1.5 N in all
      StepAt(0.6, ReleaseStep{}),
      StepAfter(0.0, past_45),
      StepAfter(0.0, HoldStep{30 * kDeg}),
      StepAt(2.0, ReleaseStep{}),
  };
}

// The same rig for both: a cart so heavy that it stays put, so the two
// runners' carts (drivetrain and motor against an ideal actuator) do not
// matter to the pendulum.
Scenario Base(std::vector<TimedStep> steps) {
  Scenario s;
  s.name = "steps";
  s.duration_s = 3.5;
  s.initial.theta_rad = 10 * kDeg;
  s.plant_overrides["cart_pendulum.cart_mass_kg"] = 1000.0;
  s.recording.sample_period_s = 1e-3;
  s.recording.serial_log = false;
  s.steps = std::move(steps);
  return s;
}

RunResult RunFirmware(std::vector<TimedStep> steps) {
  Scenario s = Base(std::move(steps));
  s.firmware = test::FixtureElf("hello");
  s.wiring.rig_attached = false;  // the sketch runs alone: no force on the cart
  Engine engine(s);
  return engine.Run();
}

RunResult RunModel(std::vector<TimedStep> steps) {
  Scenario s = Base(std::move(steps));
  s.controller = Scenario::Controller::kModel;  // no gains: the controller's force is 0
  s.model.integration_step_s = 1e-3;            // a step per sample: the fall watch sees the samples
  return RunModelInTheLoop(s);
}

const Sample& SampleAt(const RunResult& r, double t_s) {
  const auto it =
      std::find_if(r.samples.begin(), r.samples.end(), [&](const Sample& s) { return s[kColTime_s] >= t_s - 1e-9; });
  EXPECT_NE(it, r.samples.end()) << "no sample at " << t_s << " s";
  return it == r.samples.end() ? r.samples.back() : *it;
}

double WrappedAbsDeg(double theta_deg) { return std::fabs(std::remainder(theta_deg, 360.0)); }

// max |theta| of the samples from t_s on, free and once up (as the summary means it).
double FreePeakFrom(const RunResult& r, double t_s) {
  double peak = 0.0;
  bool up = false;
  for (const Sample& s : r.samples) {
    if (s[kColTime_s] < t_s - 1e-9 || s[kColHeld] != 0.0) continue;
    up = up || WrappedAbsDeg(s[kColTheta_deg]) < 90.0;
    if (up) peak = std::max(peak, WrappedAbsDeg(s[kColTheta_deg]));
  }
  return peak;
}

// When the hand caught the pendulum between the two releases.
double CatchTime(const RunResult& r) {
  for (const Sample& s : r.samples) {
    if (s[kColTime_s] > 0.6 && s[kColHeld] != 0.0) return s[kColTime_s];
  }
  return -1.0;
}

TEST(StepSemantics, FirmwareEngineAndModelRunnerRunTheSameStepsAlike) {
  const RunResult fw = RunFirmware(HoldPushReleaseCatchFall());
  const RunResult mil = RunModel(HoldPushReleaseCatchFall());
  for (const RunResult* r : {&fw, &mil}) {
    const char* who = r == &fw ? "firmware engine" : "model runner";
    SCOPED_TRACE(who);
    // Held from 0 to the release at 0.6 s, free until the catch, held until 2 s.
    EXPECT_EQ(SampleAt(*r, 0.1)[kColHeld], 1.0);
    EXPECT_EQ(SampleAt(*r, 0.59)[kColHeld], 1.0);
    EXPECT_EQ(SampleAt(*r, 0.61)[kColHeld], 0.0);
    EXPECT_EQ(SampleAt(*r, 1.99)[kColHeld], 1.0);
    EXPECT_EQ(SampleAt(*r, 2.01)[kColHeld], 0.0);
    EXPECT_NEAR(SampleAt(*r, 0.59)[kColTheta_deg], 10.0, 0.5) << "the hand held where it took the pendulum";
    EXPECT_NEAR(SampleAt(*r, 1.99)[kColTheta_deg], 30.0, 0.5) << "the hand moved it to 30 deg";
    // Pushes superpose while they overlap.
    EXPECT_EQ(SampleAt(*r, 0.15)[kColDisturbanceCart_n], 0.0);
    EXPECT_EQ(SampleAt(*r, 0.25)[kColDisturbanceCart_n], 1.0);
    EXPECT_EQ(SampleAt(*r, 0.35)[kColDisturbanceCart_n], 1.5);
    EXPECT_EQ(SampleAt(*r, 0.45)[kColDisturbanceCart_n], 1.0);
    EXPECT_EQ(SampleAt(*r, 0.55)[kColDisturbanceCart_n], 0.0);
    EXPECT_EQ(SampleAt(*r, 0.27)[kColDisturbancePendulum_n], 0.2);
    EXPECT_EQ(SampleAt(*r, 0.32)[kColDisturbancePendulum_n], 0.0);
    // Caught at 45 deg: no fall then. Let go at 2 s, it falls, swings on
    // down, and the peak is the free swing after the last release.
    ASSERT_TRUE(r->fell_at_s);
    EXPECT_GT(*r->fell_at_s, 2.0);
    EXPECT_EQ(r->outcome, Outcome::kFell);
    EXPECT_GT(r->max_abs_theta_deg, 150.0);
    EXPECT_NEAR(r->max_abs_theta_deg, FreePeakFrom(*r, 2.0), 1e-9);
  }
  // The physics of the two runners differ a little (drivetrain against ideal
  // actuator, the engine's plan against fixed RK4), the steps' effect not.
  EXPECT_NEAR(CatchTime(fw), CatchTime(mil), 0.01);
  EXPECT_NEAR(*fw.fell_at_s, *mil.fell_at_s, 0.02);
  EXPECT_NEAR(fw.max_abs_theta_deg, mil.max_abs_theta_deg, 2.0);
}

// A `set` changes the plant's parameters and nothing the steps did: the hand
// still holds, and a wait at the same instant reads the state there (the
// engine used to fail: the plant it rebuilt had no step to read).
TEST(StepSemantics, ASetKeepsTheHoldAndAWaitRightAfterItReadsTheState) {
  WaitUntilStep tilted;
  tilted.condition = {"theta_deg", CompareOp::kAbsAbove, 5.0, std::nullopt};
  tilted.timeout_s = 1.0;
  const std::vector<TimedStep> steps = {
      StepAt(0.0, HoldStep{10 * kDeg}),
      StepAt(0.3, SetStep{"plant.cart_pendulum.pole_mass_kg", 0.05}),
      StepAfter(0.0, tilted),
      StepAfter(0.0, ReleaseStep{}),
  };
  const RunResult fw = RunFirmware(steps);
  const RunResult mil = RunModel(steps);
  for (const RunResult* r : {&fw, &mil}) {
    SCOPED_TRACE(r == &fw ? "firmware engine" : "model runner");
    EXPECT_EQ(SampleAt(*r, 0.299)[kColHeld], 1.0);
    EXPECT_NEAR(SampleAt(*r, 0.299)[kColTheta_deg], 10.0, 0.5);
    EXPECT_EQ(SampleAt(*r, 0.301)[kColHeld], 0.0) << "the wait held at once: released at the set";
    EXPECT_EQ(r->outcome, Outcome::kFell);
  }
}

// The hand's rate set mid-run slows the hand from then on, in both runners
// (the model runner used to note it as a sensor setting with no effect).
TEST(StepSemantics, ASetHandRateTakesEffectInBothRunners) {
  const std::vector<TimedStep> steps = {
      StepAt(0.0, HoldStep{10 * kDeg}),
      StepAt(0.1, SetStep{"sensors.hand.max_rate_rad_per_s", 10 * kDeg}),
      StepAfter(0.0, HoldStep{0.0}),  // from 10 deg to 0 at 10 deg/s: there at 1.1 s
      StepAt(1.5, ReleaseStep{}),
  };
  const RunResult fw = RunFirmware(steps);
  const RunResult mil = RunModel(steps);
  for (const RunResult* r : {&fw, &mil}) {
    SCOPED_TRACE(r == &fw ? "firmware engine" : "model runner");
    EXPECT_NEAR(SampleAt(*r, 0.6)[kColTheta_deg], 5.0, 0.5);
    EXPECT_NEAR(SampleAt(*r, 1.4)[kColTheta_deg], 0.0, 0.5);
    EXPECT_TRUE(r->step_notes.empty()) << r->step_notes.front();
  }
}

// Disagreement 1: the model runner cleared the peak at a hold, the engine at
// the release. The peak is the free pendulum's since the last release (the
// metrics' default window), so a run that ends held keeps its free swing.
TEST(StepSemantics, APeakSurvivesAHoldInBothRunners) {
  const std::vector<TimedStep> steps = {StepAt(0.3, HoldStep{0.0})};  // free from 10 deg, then caught
  const RunResult fw = RunFirmware(steps);
  const RunResult mil = RunModel(steps);
  for (const RunResult* r : {&fw, &mil}) {
    SCOPED_TRACE(r == &fw ? "firmware engine" : "model runner");
    EXPECT_GT(r->max_abs_theta_deg, 12.0);  // it fell on for 0.3 s before the hand took it
    EXPECT_NEAR(r->max_abs_theta_deg, FreePeakFrom(*r, 0.0), 1e-9);
  }
  EXPECT_NEAR(fw.max_abs_theta_deg, mil.max_abs_theta_deg, 0.5);
}

// Disagreement 2: the model runner's later push replaced the earlier one.
TEST(StepSemantics, TheModelRunnerSumsOverlappingPushes) {
  const RunResult mil =
      RunModel({StepAt(0.0, HoldStep{10 * kDeg}), StepAt(0.1, DisturbStep{1.0, 0.3, ForcePoint::kCart}),
                StepAt(0.2, DisturbStep{-0.25, 0.05, ForcePoint::kCart}),
                StepAt(0.2, DisturbStep{0.1, 0.2, ForcePoint::kPendulumCom}),
                StepAt(0.25, DisturbStep{0.3, 0.1, ForcePoint::kPendulumCom})});
  EXPECT_EQ(SampleAt(mil, 0.15)[kColDisturbanceCart_n], 1.0);
  EXPECT_EQ(SampleAt(mil, 0.22)[kColDisturbanceCart_n], 0.75);
  EXPECT_EQ(SampleAt(mil, 0.3)[kColDisturbanceCart_n], 1.0);  // the short push is over, the long one not
  EXPECT_EQ(SampleAt(mil, 0.45)[kColDisturbanceCart_n], 0.0);
  EXPECT_DOUBLE_EQ(SampleAt(mil, 0.3)[kColDisturbancePendulum_n], 0.4);
  EXPECT_DOUBLE_EQ(SampleAt(mil, 0.38)[kColDisturbancePendulum_n], 0.1);  // the 0.3 N push ended at 0.35 s
  EXPECT_EQ(SampleAt(mil, 0.45)[kColDisturbancePendulum_n], 0.0);
}

// Disagreement 3: an operator the model runner did not know became abs>; the
// engine threw mid-run. Now a comparison is a CompareOp from the file's key,
// and a key that is none is the loader's error at its line (exit 2).
class UnknownComparison : public test::ScenarioDirTest {};

TEST_F(UnknownComparison, IsAnInputErrorNamingTheFileLineAndKey) {
  const std::string text =
      "name: t\nfirmware: fw/hello.elf\nduration: 1 s\nsteps:\n"
      "  - wait_until: {signal: theta, abs_bellow: 5 deg, timeout: 1 s}\n";
  const std::string error = ErrorOf(text);
  EXPECT_EQ(error.rfind("s.yaml:5:", 0), 0u) << error;
  EXPECT_NE(error.find("abs_bellow"), std::string::npos) << error;
  try {
    LoadScenario(Write(text));
    ADD_FAILURE() << "loaded";
  } catch (const InputError&) {  // what `cosim` exits 2 for
  }
  // The keys the file may use each load as their own comparison.
  const Scenario s = Load(
      "name: t\nfirmware: fw/hello.elf\nduration: 1 s\nsteps:\n"
      "  - wait_until: {signal: theta, abs_above: 5 deg, timeout: 1 s}\n"
      "  - wait_until: {signal: theta, at_most: 5 deg, timeout: 1 s}\n");
  EXPECT_EQ(std::get<WaitUntilStep>(s.steps[0].action).condition.op, CompareOp::kAbsAbove);
  EXPECT_EQ(std::get<WaitUntilStep>(s.steps[1].action).condition.op, CompareOp::kAtMost);
}

}  // namespace
}  // namespace cosim
