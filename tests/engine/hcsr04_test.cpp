// The HC-SR04 part: trigger validation, the module ignoring TRIG while busy,
// exact echo timing, and a sketch measuring the echo with pulseIn().
#include "cosim/hcsr04.h"

#include <gtest/gtest.h>

#include <vector>

#include "cosim/input_pins.h"
#include "engine_test_util.h"
#include "fixture_path.h"

namespace cosim {
namespace {

constexpr PinRef kTrig{'A', 2, 24};
constexpr PinRef kEcho{'A', 3, 25};

class FixedEcho final : public SonarEchoSource {
 public:
  FixedEcho(Cycles delay, Cycles width) : delay_(delay), width_(width) {}
  EchoTiming Ping(Cycles trigger_fall) noexcept override {
    falls.push_back(trigger_fall);
    return {delay_, width_};
  }
  std::vector<Cycles> falls;

 private:
  Cycles delay_, width_;
};

// Records the cycles at which a pin changes.
struct EdgeLog {
  avr_t* avr;
  std::vector<std::pair<Cycles, bool>> edges;
  static void OnChange(avr_irq_t*, std::uint32_t value, void* self) noexcept {
    auto* log = static_cast<EdgeLog*>(self);
    log->edges.push_back({Cycles{log->avr->cycle}, value != 0});
  }
};

TEST(Hcsr04, EchoRisesAfterTheBurstAndLastsTheRoundTrip) {
  Avr avr(test::FixtureElf("hello"));  // leaves PA2/PA3 alone: the test plays the firmware
  InputPins pins(avr);
  FixedEcho source(Cycles{3200}, Cycles{9328});  // 200 us burst, 583 us (10 cm at 20 degC)
  Hcsr04 sonar(avr, pins, source, {kTrig, kEcho});
  sonar.Attach();
  EdgeLog echo{avr.raw(), {}};
  avr_irq_register_notify(avr.PinIrq('A', 3), &EdgeLog::OnChange, &echo);

  avr_irq_t* trig = avr.PinIrq('A', 2);
  avr.RunUntil(Cycles{100'000});
  avr_raise_irq(trig, 1);
  avr.RunUntil(Cycles{100'000 + 100});  // 6.25 us: too short to trigger
  avr_raise_irq(trig, 0);
  avr.RunUntil(Cycles{200'000});
  EXPECT_TRUE(echo.edges.empty()) << "a trigger pulse under 10 us is ignored";

  avr_raise_irq(trig, 1);
  avr.RunUntil(Cycles{200'000 + 170});
  const Cycles fall = avr.cycle();
  avr_raise_irq(trig, 0);
  avr.RunUntil(Cycles{200'000 + 170 + 3200 + 1000});
  avr_raise_irq(trig, 1);  // re-triggered while the echo is high: the module is busy
  avr.RunUntil(Cycles{200'000 + 170 + 3200 + 1200});
  avr_raise_irq(trig, 0);
  avr.RunUntil(Cycles{400'000});

  ASSERT_EQ(echo.edges.size(), 2u);
  EXPECT_TRUE(echo.edges[0].second);
  EXPECT_FALSE(echo.edges[1].second);
  EXPECT_GE(echo.edges[0].first.count, fall.count + 3200);
  EXPECT_LE(echo.edges[0].first.count, fall.count + 3200 + 4);
  EXPECT_NEAR(double((echo.edges[1].first - echo.edges[0].first).count), 9328.0, 4.0);
  EXPECT_EQ(sonar.measurements(), 1u);
  EXPECT_EQ(sonar.ignored_triggers(), 1u);
  EXPECT_EQ(sonar.last_echo_width().count, 9328u);
  avr_irq_unregister_notify(avr.PinIrq('A', 3), &EdgeLog::OnChange, &echo);
}

TEST(Hcsr04, PulseInMeasuresTheEchoWidth) {
  Avr avr(test::FixtureElf("sonar_echo"));
  InputPins pins(avr);
  FixedEcho source(Cycles{3200}, Cycles{9328});  // 583 us
  Hcsr04 sonar(avr, pins, source, {kTrig, kEcho});
  sonar.Attach();
  avr.RunUntil(Cycles{test::kFcpuHz / 4});
  EXPECT_GE(test::ReadVariable(avr, "pings"), 5.0);
  EXPECT_EQ(double(sonar.measurements()), test::ReadVariable(avr, "pings"));
  // The trigger the sketch sends is 10 us plus digitalWrite's own time.
  for (std::size_t i = 1; i < source.falls.size(); ++i) {
    EXPECT_GT((source.falls[i] - source.falls[i - 1]).count, 20u * 16'000u) << "one ping per loop";
  }
  // pulseIn counts loop iterations; the Arduino core converts them assuming
  // its loop's cycle count, so a real Mega reads within a few us of the width.
  EXPECT_NEAR(test::ReadVariable(avr, "echo_us"), 583.0, 6.0);
}

// The echo cycle: triggers sooner than it after the last answered one are
// counted (answered unless a lockout is set); inside the lockout the module
// stays silent: no ECHO edge at all.
TEST(Hcsr04, TriggersInsideTheEchoCycleAreCountedAndInsideTheLockoutUnanswered) {
  Avr avr(test::FixtureElf("hello"));
  InputPins pins(avr);
  FixedEcho source(Cycles{3200}, Cycles{9328});
  Hcsr04Config config{kTrig, kEcho};
  config.min_cycle_s = 60e-3;
  config.lockout_s = 25e-3;
  Hcsr04 sonar(avr, pins, source, config);
  sonar.Attach();
  EdgeLog echo{avr.raw(), {}};
  avr_irq_register_notify(avr.PinIrq('A', 3), &EdgeLog::OnChange, &echo);
  avr_irq_t* trig = avr.PinIrq('A', 2);
  // Triggers at 10 ms (answered), 20 and 30 ms (inside the 25 ms lockout:
  // silent), 40 ms (answered, but early), 50 ms (silent), 110 ms (a full cycle later).
  const std::uint64_t ms = 16'000;
  for (std::uint64_t at_ms : {10u, 20u, 30u, 40u, 50u, 110u}) {
    avr.RunUntil(Cycles{at_ms * ms});
    avr_raise_irq(trig, 1);
    avr.RunUntil(Cycles{at_ms * ms + 200});  // 12.5 us
    avr_raise_irq(trig, 0);
  }
  avr.RunUntil(Cycles{130 * ms});
  EXPECT_EQ(source.falls.size(), 3u) << "answered: 10 ms, 40 ms, 110 ms";
  EXPECT_EQ(sonar.measurements(), 3u);
  EXPECT_EQ(echo.edges.size(), 6u) << "one ECHO pulse per answered trigger, none for the others";
  EXPECT_EQ(sonar.lockout_ignored_triggers(), 3u);
  EXPECT_EQ(sonar.ignored_triggers(), 0u);
  EXPECT_EQ(sonar.early_triggers(), 4u) << "20, 30, 40, 50 ms: each under 60 ms after an answered one";
  ASSERT_TRUE(sonar.shortest_trigger_interval());
  EXPECT_EQ(sonar.shortest_trigger_interval()->count, 10 * ms);
  avr_irq_unregister_notify(avr.PinIrq('A', 3), &EdgeLog::OnChange, &echo);
}

// A sketch pinging every 10 ms with pulseIn (fixture fast_ping, TRIG 30 =
// PC7, ECHO 31 = PC6): by default every ping is answered and all but the
// first are early; a 60 ms lockout leaves five of every six without an echo,
// which the sketch reads as 0.
struct FastPingRun {
  double sent, heard, silent, width_us;
  std::uint64_t early, lockout_ignored, measurements;
};
FastPingRun RunFastPing(double lockout_s) {
  Avr avr(test::FixtureElf("fast_ping"));
  InputPins pins(avr);
  FixedEcho source(Cycles{3200}, Cycles{9328});  // 583 us: 10 cm
  Hcsr04Config config{{'C', 7, 30}, {'C', 6, 31}};
  config.min_cycle_s = 60e-3;
  config.lockout_s = lockout_s;
  Hcsr04 sonar(avr, pins, source, config);
  sonar.Attach();
  avr.RunUntil(Cycles{test::kFcpuHz / 2});
  return {test::ReadVariable(avr, "pings_sent"),
          test::ReadVariable(avr, "pings_heard"),
          test::ReadVariable(avr, "pings_silent"),
          test::ReadVariable(avr, "last_width_us"),
          sonar.early_triggers(),
          sonar.lockout_ignored_triggers(),
          sonar.measurements()};
}

TEST(Hcsr04, PingsEvery10MsAreAnsweredAndCountedEarly) {
  const FastPingRun r = RunFastPing(0.0);
  EXPECT_GE(r.sent, 45.0);
  EXPECT_LE(r.sent, 51.0);
  EXPECT_EQ(r.heard, r.sent) << "the module answers whenever its ECHO is low";
  EXPECT_EQ(r.silent, 0.0);
  EXPECT_NEAR(r.width_us, 583.0, 6.0);
  EXPECT_EQ(double(r.early), r.sent - 1.0) << "every ping but the first is 10 ms after an answered one";
  EXPECT_EQ(r.lockout_ignored, 0u);
}

TEST(Hcsr04, ALockoutLeavesPingsInsideItWithoutAnEcho) {
  const FastPingRun r = RunFastPing(60e-3);
  EXPECT_GE(r.sent, 45.0);
  EXPECT_EQ(r.heard + r.silent, r.sent);
  EXPECT_EQ(double(r.measurements), r.heard) << "pulseIn read every echo the module sent";
  EXPECT_EQ(double(r.lockout_ignored), r.silent) << "each silent ping is one the lockout swallowed";
  // One ping in six is answered (0, 60, 120 ... ms).
  EXPECT_NEAR(r.heard / r.sent, 1.0 / 6.0, 0.03);
  EXPECT_NEAR(r.width_us, 583.0, 6.0);
}

}  // namespace
}  // namespace cosim
