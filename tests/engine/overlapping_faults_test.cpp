// Faults of one kind that overlap: the latest begun is in force while it
// acts, and when it ends the one it interrupted is back (it used to end the
// outer fault too); a supply sag gives the supply back as the `set` steps
// left it, not as the scenario began. sonar_echo pings every 20 ms and never
// drives the motor, so the pendulum hangs still and the encoder's pins stay
// at their phase unless a fault holds them.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "cosim/engine.h"
#include "engine_test_util.h"
#include "fixture_path.h"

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

// Every look in (from_s, to_s) has `pred`, and there is one.
template <class P>
void ExpectDuring(const std::vector<Look>& looks, double from_s, double to_s, P pred, const char* what) {
  int seen = 0;
  for (const Look& l : looks) {
    if (l.t_s <= from_s + 1e-3 || l.t_s >= to_s - 1e-3) continue;
    ++seen;
    EXPECT_TRUE(pred(l)) << what << " at " << l.t_s << " s: supply " << l.supply_v << " V, A " << l.encoder_a;
  }
  EXPECT_GT(seen, 0) << what;
}

TEST(OverlappingFaults, TheInnerEndsFirstAndTheOuterHoldsUntilItsOwnEnd) {
  Scenario s = test::FirmwareScenario(test::FixtureElf("sonar_echo"), 0.8);
  s.recording.sample_period_s = 1e-3;
  RunResult probe;
  const bool phase_a = RunLooking(s, probe).front().encoder_a;  // the hanging pendulum's level on A

  s.steps = {
      test::At(0.1, SetStep{"plant.bridge.supply_voltage_v", 10.0}),
      test::At(0.2, Sag(8.0, 0.4)),  // 0.2 .. 0.6 s
      test::At(0.2, Dropout(0.4)),
      test::At(0.2, StuckA(!phase_a, 0.4)),
      test::At(0.3, Sag(4.0, 0.1)),  // 0.3 .. 0.4 s, inside the first
      test::At(0.3, Dropout(0.1)),
      test::At(0.3, StuckA(phase_a, 0.1)),
      test::At(0.35, SetStep{"plant.bridge.supply_voltage_v", 11.0}),  // during the sags: from when they end
  };
  RunResult r;
  const std::vector<Look> looks = RunLooking(s, r);
  ExpectDuring(
      looks, 0.0, 0.1, [](const Look& l) { return l.supply_v == 12.0; }, "the preset's supply");
  ExpectDuring(
      looks, 0.1, 0.2, [](const Look& l) { return l.supply_v == 10.0; }, "the set supply");
  ExpectDuring(
      looks, 0.2, 0.3, [](const Look& l) { return l.supply_v == 8.0; }, "the first sag");
  ExpectDuring(
      looks, 0.3, 0.4, [](const Look& l) { return l.supply_v == 4.0; }, "the second sag");
  ExpectDuring(
      looks, 0.4, 0.6, [](const Look& l) { return l.supply_v == 8.0; }, "the first sag again");
  ExpectDuring(
      looks, 0.6, 0.8, [](const Look& l) { return l.supply_v == 11.0; }, "the supply the last set left");

  ExpectDuring(
      looks, 0.0, 0.2, [&](const Look& l) { return l.encoder_a == phase_a; }, "A at its phase");
  ExpectDuring(
      looks, 0.2, 0.3, [&](const Look& l) { return l.encoder_a == !phase_a; }, "A held by the first fault");
  ExpectDuring(
      looks, 0.3, 0.4, [&](const Look& l) { return l.encoder_a == phase_a; }, "A held by the second");
  ExpectDuring(
      looks, 0.4, 0.6, [&](const Look& l) { return l.encoder_a == !phase_a; }, "A held by the first again");
  ExpectDuring(
      looks, 0.6, 0.8, [&](const Look& l) { return l.encoder_a == phase_a; }, "A free again");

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

}  // namespace
}  // namespace cosim
