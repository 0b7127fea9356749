// Faults of one kind that overlap: the latest begun is in force while it
// acts, and when it ends the one it interrupted is back (it used to end the
// outer fault too); a supply sag gives the supply back as the `set` steps
// left it, not as the scenario began. sonar_echo pings every 20 ms and never
// drives the motor, so the pendulum hangs still and the encoder's pins stay
// at their phase unless a fault holds them.
#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <vector>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"
#include "foreign_rig.h"

namespace cosim {
namespace {

class YieldHook final : public EngineHook {
 public:
  std::function<void(Engine&, Cycles)> on_yield;
  void OnYield(Engine& e, Cycles now) override { on_yield(e, now); }
};

FaultStep Sag(double supply_v, double duration_s) {
  FaultStep f;
  f.kind = FaultKind::kMotorSupplySag;
  f.supply_v = supply_v;
  f.duration_s = duration_s;
  return f;
}
FaultStep Dropout(double duration_s) {
  FaultStep f;
  f.kind = FaultKind::kSonarDropout;
  f.duration_s = duration_s;
  return f;
}
FaultStep StuckA(bool level, double duration_s) {
  FaultStep f;
  f.kind = FaultKind::kEncoderChannelStuck;
  f.channel = 'A';
  f.stuck_level = level;
  f.duration_s = duration_s;
  return f;
}

struct Look {
  double t_s;
  double supply_v;
  bool encoder_a;
};

// The supply in force and encoder A's pin about every millisecond.
std::vector<Look> RunLooking(const Scenario& s, RunResult& result) {
  Engine engine(s);
  std::vector<Look> looks;
  YieldHook hook;
  hook.on_yield = [&](Engine& e, Cycles now) {
    const PinRef a = s.wiring.encoder_a;
    looks.push_back({ToSeconds(now, test::kFcpuHz), e.plant().params().bridge.supply_voltage_v,
                     e.avr().PinIrq(a.port, a.bit)->value != 0});
  };
  engine.AddHook(&hook);
  result = engine.Run();
  return looks;
}

// What a window of the run must show: the supply in force, and encoder A's
// level if a fault holds it (or, for the still pendulum, its phase).
struct Window {
  double from_s, to_s;
  double supply_v;
  std::optional<bool> encoder_a;
  const char* what;
};

// Every look inside each window (1 ms clear of its ends) shows it, and each has one.
void ExpectWindows(const std::vector<Look>& looks, const std::vector<Window>& windows) {
  for (const Window& w : windows) {
    int seen = 0;
    for (const Look& l : looks) {
      if (l.t_s <= w.from_s + 1e-3 || l.t_s >= w.to_s - 1e-3) continue;
      ++seen;
      EXPECT_EQ(l.supply_v, w.supply_v) << w.what << " at " << l.t_s << " s";
      if (w.encoder_a) {
        EXPECT_EQ(l.encoder_a, *w.encoder_a) << w.what << " at " << l.t_s << " s";
      }
    }
    EXPECT_GT(seen, 0) << w.what;
  }
}

// One list of faults for both firmware: a set, then sags, dropouts and A
// stuck, each with an inner fault of its kind inside the outer one.
std::vector<TimedStep> NestedFaults(bool outer_a, bool inner_a) {
  return {
      test::At(0.1, SetStep{"plant.bridge.supply_voltage_v", 10.0}),
      test::At(0.2, Sag(8.0, 0.4)),  // 0.2 .. 0.6 s
      test::At(0.2, Dropout(0.4)),
      test::At(0.2, StuckA(outer_a, 0.4)),
      test::At(0.3, Sag(4.0, 0.1)),  // 0.3 .. 0.4 s, inside the first
      test::At(0.3, Dropout(0.1)),
      test::At(0.3, StuckA(inner_a, 0.1)),
      test::At(0.35, SetStep{"plant.bridge.supply_voltage_v", 11.0}),  // during the sags: from when they end
  };
}

std::vector<Window> NestedFaultWindows(bool outer_a, bool inner_a, std::optional<bool> free_a) {
  return {
      {0.0, 0.1, 12.0, free_a, "the preset's supply, A at its phase"},
      {0.1, 0.2, 10.0, free_a, "the set supply"},
      {0.2, 0.3, 8.0, outer_a, "the first sag, A held by the first fault"},
      {0.3, 0.4, 4.0, inner_a, "the second sag, A held by the second"},
      {0.4, 0.6, 8.0, outer_a, "the first sag and fault again"},
      {0.6, 0.8, 11.0, free_a, "the supply the last set left, A free again"},
  };
}

TEST(OverlappingFaults, TheInnerEndsFirstAndTheOuterHoldsUntilItsOwnEnd) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("sonar_echo"), 0.8);
  s.recording.sample_period_s = 1e-3;
  RunResult probe;
  const bool phase_a = RunLooking(s, probe).front().encoder_a;  // the hanging pendulum's level on A

  s.steps = NestedFaults(!phase_a, phase_a);
  RunResult r;
  ExpectWindows(RunLooking(s, r), NestedFaultWindows(!phase_a, phase_a, phase_a));

  // The echo column holds the last echo's width: a ping every 20 ms, so from
  // 30 ms into a window every sample shows an echo from inside it.
  double real_echo_us = -1.0, silent_us = -1.0;
  for (const Sample& smp : r.samples) {
    const double t = smp[kColTime_s], w = smp[kColEchoWidth_us];
    if (t > 0.13 && t < 0.2) real_echo_us = w;
    if (t > 0.23 && t < 0.3) silent_us = w;
  }
  ASSERT_GT(real_echo_us, 0.0);
  ASSERT_NE(silent_us, real_echo_us) << "a dropout answers with the no-echo width";
  for (const Sample& smp : r.samples) {
    const double t = smp[kColTime_s], w = smp[kColEchoWidth_us];
    if (t > 0.23 && t < 0.6) {
      EXPECT_EQ(w, silent_us) << "silent at " << t << " s";
    } else if (t > 0.63) {
      EXPECT_EQ(w, real_echo_us) << "echoing again at " << t << " s";
    }
  }
}

// The same faults on a firmware unlike ours (foreign_rig: encoder on pins
// 18/19, the bridge's ENA a 4 kHz Timer1 PWM on pin 11 that the firmware
// drives from a 200 Hz timer handler, main() asleep): the supply and the
// stuck levels follow the same rule while the cart moves.
TEST(OverlappingFaults, HoldOnAFirmwareWithOtherPinsAndA4kHzPwm) {
  Scenario s = test::ForeignRigScenario(0.8);
  const TimedStep push = s.steps.front();  // at 0.2 s: the pendulum swings, the cart moves
  s.steps = NestedFaults(true, false);
  s.steps.insert(s.steps.begin() + 1, push);
  RunResult r;
  const std::vector<Look> looks = RunLooking(s, r);
  ExpectWindows(looks, NestedFaultWindows(true, false, std::nullopt));
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.detail;
  EXPECT_GT(r.encoder_edges_sent, 0u) << "the cart moved: the encoder had edges to send";
  EXPECT_GT(looks.size(), 700u);
}

}  // namespace
}  // namespace cosim
