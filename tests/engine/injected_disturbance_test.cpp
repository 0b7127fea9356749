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
        pushed_at = e.EarliestInjectable();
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
      EXPECT_GE(live.samples[i][kColTime_s], double(pushed_at.count) / 16e6);
    }
  }
  EXPECT_NEAR(double(pushed_samples), 50.0, 1.0) << "50 ms at 1 ms samples";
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
