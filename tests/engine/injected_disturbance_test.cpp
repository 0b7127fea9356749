// Engine::InjectDisturbance: a push from outside the scenario (the live
// view's buttons) given mid-run at EarliestInjectable() makes the same run
// as one that knew it from the start (--push-replay): no plan before it can
// have reached it, so the plant's sub-steps are the same.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

// pwm_readback drives the motor open loop with a PWM: the plan is cut at its
// edges, so plans of every length come before the push.
Scenario OpenLoopDrive() {
  Scenario s = test::FirmwareScenario(test::FixtureElf("pwm_readback"), 0.4);
  s.wiring.motor_ena = PinRef{'B', 7, 13};
  s.recording.sample_period_s = 10e-6;  // one sample per quantum: the push's start is seen to the cycle
  return s;
}

class CallbackHook final : public EngineHook {
 public:
  std::function<void(Engine&)> on_attach;
  std::function<void(Engine&, Cycles)> on_yield;
  void OnAttach(Engine& e) override {
    if (on_attach) on_attach(e);
  }
  void OnYield(Engine& e, Cycles now) override {
    if (on_yield) on_yield(e, now);
  }
};

constexpr DisturbStep kPush{-0.5, 0.05, ForcePoint::kCart};

TEST(InjectedDisturbance, MidRunEqualsKnownFromTheStart) {
  const Scenario s = OpenLoopDrive();
  Cycles pushed_at{0};
  RunResult live;
  {
    Engine engine(s);
    CallbackHook hook;
    hook.on_yield = [&](Engine& e, Cycles now) {
      if (pushed_at.count == 0 && now.count >= 16'000'000 / 5) {  // 0.2 s
        // Later than the earliest: the plans between must end there.
        pushed_at = e.EarliestInjectable() + Cycles{37 * e.quantum().count};
        e.InjectDisturbance(kPush, pushed_at);
      }
    };
    engine.AddHook(&hook);
    live = engine.Run();
  }
  ASSERT_GT(pushed_at.count, 0u);
  ASSERT_GT(live.plan_cuts, 0u) << "the PWM cuts plans short: the push is not at a plan's natural end";

  RunResult replay;
  {
    Engine engine(s);
    CallbackHook hook;
    hook.on_attach = [&](Engine& e) { e.InjectDisturbance(kPush, pushed_at); };
    engine.AddHook(&hook);
    replay = engine.Run();
  }
  const RunResult untouched = Engine(s).Run();

  ASSERT_EQ(live.samples.size(), replay.samples.size());
  std::size_t pushed_samples = 0;
  double first_pushed_s = -1.0;
  for (std::size_t i = 0; i < live.samples.size(); ++i) {
    for (std::size_t c = 0; c < kSampleColumnCount; ++c) {
      const auto column = SampleColumn(c);
      ASSERT_EQ(live.samples[i][column], replay.samples[i][column])
          << kSampleColumns[c].name << " at t = " << live.samples[i][kColTime_s];
    }
    const bool pushing = live.samples[i][kColDisturbanceCart_n] != 0.0;
    pushed_samples += pushing;
    if (pushing) {
      EXPECT_EQ(live.samples[i][kColDisturbanceCart_n], kPush.force_n);
      if (first_pushed_s < 0.0) first_pushed_s = live.samples[i][kColTime_s];
    }
  }
  // From the cycle it was given (the sample there reads the state before the
  // wake applies it, the next one after), for 50 ms.
  const double pushed_at_s = double(pushed_at.count) / 16e6;
  EXPECT_GT(first_pushed_s, pushed_at_s - 1e-9);
  EXPECT_LT(first_pushed_s, pushed_at_s + 10e-6 + 1e-9);
  EXPECT_NEAR(double(pushed_samples), 5000.0, 1.0) << "50 ms at 10 us samples";
  // And the push did something.
  EXPECT_NE(live.samples.back()[kColCartPosition_m], untouched.samples.back()[kColCartPosition_m]);
}

TEST(InjectedDisturbance, APlannedCycleOrOneOffTheQuantumIsRefused) {
  Engine engine(OpenLoopDrive());
  CallbackHook hook;
  bool checked = false;
  hook.on_yield = [&](Engine& e, Cycles now) {
    if (checked || now.count < 16'000'000 / 10) return;
    checked = true;
    const Cycles earliest = e.EarliestInjectable();
    EXPECT_GT(earliest, now);
    EXPECT_THROW(e.InjectDisturbance(kPush, earliest - e.quantum()), std::invalid_argument);
    EXPECT_THROW(e.InjectDisturbance(kPush, earliest + Cycles{1}), std::invalid_argument);
    EXPECT_NO_THROW(e.InjectDisturbance(kPush, earliest));
  };
  engine.AddHook(&hook);
  engine.Run();
  EXPECT_TRUE(checked);
}

}  // namespace
}  // namespace cosim
