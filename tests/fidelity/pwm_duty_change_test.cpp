// OCR double buffering (16.5 / 17.7 "Output Compare Unit"): in fast PWM the
// new compare value is taken at BOTTOM, in phase correct PWM at TOP, so a
// duty change written mid-period never produces a pulse of neither width,
// even when the write lands between the old and the new compare value.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "cosim/avr.h"
#include "fixture_path.h"
#include "simavr_probes/atmega2560.h"
#include "simavr_probes/mega_pwm_pins.h"
#include "simavr_probes/pin_edges.h"
#include "simavr_probes/pin_waveform.h"

namespace cosim::fidelity {
namespace {

using namespace simavr_probes;

using simavr_probes::atmega2560::kFcpuHz;
// firmware/fixtures/pwm_duty_change: duties 200 and 64, switched every 10 ms
// on pin 13 (PB7, Timer/Counter0 fast PWM) and pin 5 (PE3, Timer/Counter3
// phase correct PWM).
constexpr int kHighDuty = 200;
constexpr int kLowDuty = 64;
constexpr Cycles kRunLength{250 * 16'000};
constexpr Cycles kStartup{5 * 16'000};
constexpr std::uint64_t kPwmEdgeJitterCycles = 4;

// Counts the pulses of each expected width; a pulse of any other width fails.
std::map<int, int> PulsesByDuty(const PinEdgeRecorder& pin, bool fast_pwm) {
  const double period_cycles = kFcpuHz / ArduinoPwmFrequencyHz(fast_pwm, kFcpuHz);
  std::map<int, int> counts;
  for (const HighPulse& pulse : HighPulsesIn(pin, kStartup.count, kRunLength.count)) {
    bool known = false;
    for (int duty : {kHighDuty, kLowDuty}) {
      if (std::abs(double(pulse.width_cycles) - ArduinoPwmDuty(fast_pwm, duty) * period_cycles) <=
          kPwmEdgeJitterCycles) {
        ++counts[duty];
        known = true;
      }
    }
    EXPECT_TRUE(known) << "pulse at cycle " << pulse.rise_cycle << " is " << pulse.width_cycles << " cycles wide";
  }
  return counts;
}

TEST(PwmDutyChange, FastPwmTakesTheNewCompareValueAtBottom) {
  Avr avr(test::FixtureElf("pwm_duty_change"));
  PinEdgeRecorder pin13(avr.raw(), 'B', 7);
  avr.RunUntil(kRunLength);
  ASSERT_TRUE(pin13.complete());

  const std::map<int, int> counts = PulsesByDuty(pin13, true);
  // 250 ms at 976.6 Hz, half the time at each duty
  EXPECT_GE(counts.count(kHighDuty) ? counts.at(kHighDuty) : 0, 80);
  EXPECT_GE(counts.count(kLowDuty) ? counts.at(kLowDuty) : 0, 80);

  // every period whole: rising edges (BOTTOM) exactly TOP + 1 timer clocks apart
  const double period_cycles = kFcpuHz / ArduinoPwmFrequencyHz(true, kFcpuHz);
  const std::vector<HighPulse> pulses = HighPulsesIn(pin13, kStartup.count, kRunLength.count);
  for (std::size_t i = 1; i < pulses.size(); ++i) {
    const double gap = double(pulses[i].rise_cycle - pulses[i - 1].rise_cycle);
    EXPECT_NEAR(gap, period_cycles, kPwmEdgeJitterCycles) << "rising edge at cycle " << pulses[i].rise_cycle;
  }
  EXPECT_TRUE(avr.FidelityErrors().empty()) << avr.FidelityErrors().front();
}

TEST(PwmDutyChange, PhaseCorrectPwmTakesTheNewCompareValueAtTop) {
  Avr avr(test::FixtureElf("pwm_duty_change"));
  PinEdgeRecorder pin5(avr.raw(), 'E', 3);
  avr.RunUntil(kRunLength);
  ASSERT_TRUE(pin5.complete());

  const std::map<int, int> counts = PulsesByDuty(pin5, false);
  // 250 ms at 490.2 Hz, half the time at each duty
  EXPECT_GE(counts.count(kHighDuty) ? counts.at(kHighDuty) : 0, 40);
  EXPECT_GE(counts.count(kLowDuty) ? counts.at(kLowDuty) : 0, 40);
  EXPECT_TRUE(avr.FidelityErrors().empty()) << avr.FidelityErrors().front();
}

}  // namespace
}  // namespace cosim::fidelity
