// analogWrite() on every Arduino Mega PWM pin: frequency and duty measured
// from each pin's own edges against the ATmega2560 datasheet (16.7.3 fast
// PWM on Timer/Counter0, 17.9.4 / Timer/Counter2 phase correct PWM on the
// others), steady levels for 0 and 255, no cut pulses when the duty changes
// or when the sketch keeps rewriting DDR and PORT of the PWM ports.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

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
// The fixture's schedule (firmware/fixtures/analog_write): step k gives PWM
// pin j the value kStepValues[(j + k) % 7] for 25 ms; pin 22 (PA0) toggles
// as a step begins.
constexpr std::array<int, 7> kStepValues = {1, 64, 128, 200, 254, 0, 255};
constexpr Cycles kStepLength{25 * 16'000};
// analogWrite() on all 15 pins takes well under 0.1 ms and a new OCR value
// is in use after at most one period (2.04 ms): measure from 3 ms into a step.
constexpr Cycles kSettle{3 * 16'000};
// A pin edge is reported once the instruction in progress completes.
constexpr std::uint64_t kEdgeJitterCycles = 4;

int StepValue(std::size_t pin_index, std::size_t step) { return kStepValues[(pin_index + step) % kStepValues.size()]; }

struct ScheduleRun {
  std::unique_ptr<Avr> avr;
  std::vector<std::unique_ptr<PinEdgeRecorder>> pins;  // in kMegaPwmPins order
  std::vector<Cycles> step_starts;                     // one per step, then the start of the next round
};

// Runs the fixture through one round of its 7 steps and into the next.
ScheduleRun RunSchedule() {
  ScheduleRun run;
  run.avr = std::make_unique<Avr>(test::FixtureElf("analog_write"));
  for (const MegaPwmPin& pin : kMegaPwmPins) {
    run.pins.push_back(std::make_unique<PinEdgeRecorder>(run.avr->raw(), pin.port, pin.bit));
  }
  PinEdgeRecorder marker(run.avr->raw(), 'A', 0);
  const Cycles end{(kStepValues.size() + 1) * kStepLength.count + 30 * 16'000};
  run.avr->RunUntil(end);
  for (const PinEdge& e : marker.edges()) run.step_starts.push_back(Cycles{e.cycle});
  return run;
}

void ExpectCleanRun(const ScheduleRun& run) {
  ASSERT_GE(run.step_starts.size(), kStepValues.size() + 1) << "the sketch did not step through its schedule";
  for (const auto& pin : run.pins) ASSERT_TRUE(pin->complete());
  EXPECT_TRUE(run.avr->FidelityErrors().empty()) << run.avr->FidelityErrors().front();
}

TEST(AnalogWrite, EveryPwmPinHasTheDatasheetFrequencyAndDuty) {
  const ScheduleRun run = RunSchedule();
  ExpectCleanRun(run);
  for (std::size_t step = 0; step < kStepValues.size(); ++step) {
    const Cycles begin = run.step_starts[step] + kSettle;
    const Cycles end = run.step_starts[step + 1];
    for (std::size_t j = 0; j < kMegaPwmPins.size(); ++j) {
      const MegaPwmPin& pin = kMegaPwmPins[j];
      const int value = StepValue(j, step);
      if (value == 0 || value == 255) continue;
      SCOPED_TRACE(testing::Message() << "pin " << pin.arduino_pin << " analogWrite " << value << " step " << step);
      const auto measured = MeasurePwm(*run.pins[j], begin.count, end.count);
      ASSERT_TRUE(measured.has_value()) << "no waveform";
      const double expected_hz = ArduinoPwmFrequencyHz(pin.fast_pwm, kFcpuHz);
      const double measured_hz = kFcpuHz / measured->period_cycles;
      EXPECT_NEAR(measured_hz, expected_hz, expected_hz * 1e-3);
      EXPECT_NEAR(measured->duty, ArduinoPwmDuty(pin.fast_pwm, value), 1.0 / 255);
      EXPECT_GE(measured->periods, 8);
    }
  }
}

TEST(AnalogWrite, ZeroAndFullScaleAreSteadyLowAndHigh) {
  const ScheduleRun run = RunSchedule();
  ExpectCleanRun(run);
  for (std::size_t step = 0; step < kStepValues.size(); ++step) {
    const Cycles begin = run.step_starts[step] + kSettle;
    const Cycles end = run.step_starts[step + 1];
    for (std::size_t j = 0; j < kMegaPwmPins.size(); ++j) {
      const int value = StepValue(j, step);
      if (value != 0 && value != 255) continue;
      SCOPED_TRACE(testing::Message() << "pin " << kMegaPwmPins[j].arduino_pin << " analogWrite " << value);
      EXPECT_TRUE(EdgesIn(*run.pins[j], begin.count, end.count).empty());
      EXPECT_EQ(LevelAt(*run.pins[j], begin.count), value == 255);
    }
  }
}

// 16.7.4 / 17.9.4: OCRnx is taken at TOP in phase correct mode, so every high
// pulse (centred on BOTTOM) has the width of one value, old or new; 16.7.3:
// at BOTTOM in fast PWM, so every period is whole. A pulse cut by a PORT or
// DDR write, or a missed match, has neither width.
TEST(AnalogWrite, EveryHighPulseHasTheWidthOfTheOldOrTheNewValue) {
  const ScheduleRun run = RunSchedule();
  ExpectCleanRun(run);
  for (std::size_t step = 1; step < kStepValues.size(); ++step) {
    const Cycles begin = run.step_starts[step - 1] + kSettle;
    const Cycles end = run.step_starts[step + 1];
    for (std::size_t j = 0; j < kMegaPwmPins.size(); ++j) {
      const MegaPwmPin& pin = kMegaPwmPins[j];
      const int before = StepValue(j, step - 1);
      const int after = StepValue(j, step);
      // turning the output off or on (analogWrite 0/255) legitimately cuts a pulse
      if (before == 0 || before == 255 || after == 0 || after == 255) continue;
      SCOPED_TRACE(testing::Message() << "pin " << pin.arduino_pin << " " << before << " -> " << after);
      const double period_cycles = kFcpuHz / ArduinoPwmFrequencyHz(pin.fast_pwm, kFcpuHz);
      const std::vector<HighPulse> pulses = HighPulsesIn(*run.pins[j], begin.count, end.count);
      EXPECT_GE(pulses.size(), 15u);
      for (const HighPulse& pulse : pulses) {
        const double width_before = ArduinoPwmDuty(pin.fast_pwm, before) * period_cycles;
        const double width_after = ArduinoPwmDuty(pin.fast_pwm, after) * period_cycles;
        const bool matches = std::abs(double(pulse.width_cycles) - width_before) <= kEdgeJitterCycles ||
                             std::abs(double(pulse.width_cycles) - width_after) <= kEdgeJitterCycles;
        EXPECT_TRUE(matches) << "pulse at cycle " << pulse.rise_cycle << " is " << pulse.width_cycles
                             << " cycles wide, expected " << width_before << " or " << width_after;
      }
    }
  }
}

// millis() runs on the Timer/Counter0 overflow (976.5625 Hz in fast PWM): the
// sketch's 25 ms steps must last 25 ms of simulated time, within one
// millis() tick of 1.024 ms.
TEST(AnalogWrite, MillisKeepsTimeWhilePwmRuns) {
  const ScheduleRun run = RunSchedule();
  ExpectCleanRun(run);
  for (std::size_t step = 1; step < run.step_starts.size(); ++step) {
    const double step_ms = ToSeconds(run.step_starts[step] - run.step_starts[step - 1], kFcpuHz) * 1e3;
    EXPECT_NEAR(step_ms, ToSeconds(kStepLength, kFcpuHz) * 1e3, 1.024) << "step " << step;
  }
}

}  // namespace
}  // namespace cosim::fidelity
